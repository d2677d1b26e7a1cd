#!/usr/bin/env python3
"""Writes the ERD profilometer samples of the tests and docs: two wheel tracks
of a synthetic road (our own data: two sinusoids and a bump, in mm), 0.05 m
apart, 400 m, as text (two_tracks.erd) and as binary float32 (two_tracks_bin.erd
with two_tracks_bin.bin). Run from this directory: python3 make_erd.py.
"""
import math
import struct

SAMPLES = 8001
SPACING = 0.05


def tracks(i):
    x = i * SPACING
    left = 3.0 * math.sin(2 * math.pi * x / 12.5) + 1.2 * math.sin(2 * math.pi * x / 2.2 + 0.7)
    right = 2.5 * math.sin(2 * math.pi * x / 12.5 + 0.4) + 1.0 * math.sin(2 * math.pi * x / 2.2 + 1.9)
    if 200.0 <= x <= 203.0:  # a 20 mm bump, 3 m long, across both tracks
        bump = 20.0 * math.sin(math.pi * (x - 200.0) / 3.0) ** 2
        left += bump
        right += bump
    return left, right


def header(storage, value_bytes, title):
    return ("ERDFILEV2.00\n"
            f"     2, {SAMPLES:6d}, {storage:6d},      1, {value_bytes:6d},  0.5000000E-01,     -1,\n"
            f"TITLE   {title}\n"
            "SHORTNAMLeft    Right   \n"
            "UNITSNAMmm      mm      \n"
            "XUNITS  m\n"
            "END\n")


rows = [tracks(i) for i in range(SAMPLES)]
with open("two_tracks.erd", "w") as f:
    f.write(header(-1, 5, "synthetic two-track profile (halftruck tests), text data"))
    for left, right in rows:
        f.write(f"{left:12.5f}{right:12.5f}\n")
with open("two_tracks_bin.erd", "w") as f:
    f.write(header(1, 4, "synthetic two-track profile (halftruck tests), binary data"))
with open("two_tracks_bin.bin", "wb") as f:
    f.write(struct.pack(f"<{2 * SAMPLES}f", *[v for row in rows for v in row]))
