#!/usr/bin/env python3
"""One-off extraction of a wheel track from an OpenCRG KRBI file into the CSV
profile format (distance_m,elevation_m). Used once to make
belgian_block_track.csv; the tool's own OpenCRG reader lives in host-sim.

KRBI layout as found in the file: text header ending with a line of '$'
characters, then big-endian float32 rows of [phi, section 1 .. section N],
one row per u step; phi of the first row is NaN (headings are per segment) and
the data are NaN-padded to whole 80-byte records.
"""
import math
import struct
import sys


def header_value(text, key):
    for line in text.splitlines():
        if line.strip().lower().startswith(key):
            return float(line.split("=", 1)[1].split("!")[0])
    raise SystemExit(f"missing {key}")


def main(path, v_m, out):
    data = open(path, "rb").read()
    end = data.find(b"\n", data.find(b"$$$$")) + 1
    text = data[:end].decode("latin1")
    u0 = header_value(text, "reference_line_start_u")
    u1 = header_value(text, "reference_line_end_u")
    du = header_value(text, "reference_line_increment")
    vr = header_value(text, "long_section_v_right")
    vl = header_value(text, "long_section_v_left")
    dv = header_value(text, "long_section_v_increment")
    rows = round((u1 - u0) / du) + 1
    sections = round((vl - vr) / dv) + 1
    width = sections + 1
    count = rows * width
    values = struct.unpack(f">{count}f", data[end:end + 4 * count])
    column = 1 + round((v_m - vr) / dv)
    with open(out, "w") as f:
        f.write(f"# OpenCRG {path.split('/')[-1]}: track at v = {v_m} m, u from {u0} to {u1} m\n")
        f.write("# (c) ASAM e.V. 2020, data by DaimlerChrysler 2005; Apache-2.0, see LICENSE-Apache-2.0.txt\n")
        f.write("# distance is u - u_start along the reference line; elevation in metres as scanned\n")
        f.write("distance_m,elevation_m\n")
        for r in range(rows):
            z = values[r * width + column]
            if math.isnan(z):
                raise SystemExit(f"NaN at row {r}")
            f.write(f"{r * du:.2f},{z:.6f}\n")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]), sys.argv[3])
