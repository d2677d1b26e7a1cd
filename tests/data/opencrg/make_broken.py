#!/usr/bin/env python3
"""Writes the corpus of broken OpenCRG files in broken/: each breaks one rule,
and tests/host/opencrg_reader_test.cpp expects its own message for each.
Run from this directory: python3 make_broken.py. (Files named fuzz_*.crg are
inputs the fuzzer found; this script leaves them alone.)
"""
import math
import os
import random
import struct

CT = "$CT\nA small synthetic road for the reader's tests.\n$\n"
ROAD = {
    "REFERENCE_LINE_START_U": "0.0",
    "REFERENCE_LINE_END_U": "4.0",
    "REFERENCE_LINE_INCREMENT": "1.0",
    "LONG_SECTION_V_RIGHT": "-0.5",
    "LONG_SECTION_V_LEFT": "0.5",
    "LONG_SECTION_V_INCREMENT": "0.5",
}
SECTIONS = ["D:long section 1,m", "D:long section 2,m", "D:long section 3,m"]
ROWS = [[0.0, 0.01 * r, 0.02] for r in range(5)]


def road_block(road):
    return "$ROAD_CRG\n" + "".join(f"{k} = {v}\n" for k, v in road.items()) + "$\n"


def kd_block(fmt, channels, u_line=None):
    lines = [f"#:{fmt}"] if fmt else []
    if u_line:
        lines.append(u_line)
    return "$KD_DEFINITION\n" + "".join(l + "\n" for l in lines + channels) + "$\n"


def field(v, width=10):
    if isinstance(v, str):
        return v.rjust(width)
    return f"{v:{width}.7f}"[:width] if width == 10 else f"{v:{width}.12f}"


def ascii_rows(rows, width=10):
    per = 80 // width
    out = ""
    for row in rows:
        for i in range(0, len(row), per):
            out += "".join(field(v, width) for v in row[i:i + per]) + "\n"
    return out


def ascii_file(road=None, channels=None, rows=None, fmt="LRFI", extra="", width=10, u_line=None):
    road = ROAD if road is None else road
    return (CT + road_block(road) + kd_block(fmt, SECTIONS if channels is None else channels, u_line) + extra +
            "$$$$\n" + ascii_rows(ROWS if rows is None else rows, width))


BINARY_ROAD = dict(ROAD, REFERENCE_LINE_END_U="3.0")


def binary_file(road=None, rows=None, pad_value=math.nan, extra_bytes=b"", cut=0):
    """KRBI, 4 rows of phi + 3 long sections (64 bytes, then 16 bytes of NaN
    padding); phi of the first row is unused (NaN)."""
    road = BINARY_ROAD if road is None else road
    rows = [[math.nan] + ROWS[0]] + [[0.0] + r for r in ROWS[1:4]] if rows is None else rows
    values = [v for row in rows for v in row]
    while (len(values) * 4) % 80:
        values.append(pad_value)
    data = struct.pack(f">{len(values)}f", *values) + extra_bytes
    head = CT + road_block(road) + kd_block("KRBI", ["D:reference line phi,rad"] + SECTIONS) + "$$$$\n"
    data = head.encode() + data
    return data[:len(data) - cut] if cut else data


def with_road(**changes):
    road = dict(ROAD)
    for k, v in changes.items():
        if v is None:
            road.pop(k, None)
        else:
            road[k] = v
    return road


def files():
    rng = random.Random(8608)
    f = {}
    f["empty.crg"] = ""
    f["binary_garbage.crg"] = bytes(rng.randrange(256) for _ in range(600))
    f["not_ct_first.crg"] = road_block(ROAD) + CT
    f["truncated_header.crg"] = ascii_file()[:len(CT) + 40]
    f["no_separator.crg"] = CT + road_block(ROAD) + kd_block("LRFI", SECTIONS)
    f["missing_road_crg.crg"] = CT + kd_block("LRFI", SECTIONS) + "$$$$\n" + ascii_rows(ROWS)
    f["missing_kd_definition.crg"] = CT + road_block(ROAD) + "$$$$\n" + ascii_rows(ROWS)
    f["missing_increment.crg"] = ascii_file(road=with_road(REFERENCE_LINE_INCREMENT=None))
    f["increment_zero.crg"] = ascii_file(road=with_road(REFERENCE_LINE_INCREMENT="0.0"))
    f["increment_negative.crg"] = ascii_file(road=with_road(REFERENCE_LINE_INCREMENT="-1.0"))
    f["increment_huge.crg"] = ascii_file(road=with_road(REFERENCE_LINE_INCREMENT="1e300", REFERENCE_LINE_END_U="4e300"))
    f["v_position_huge.crg"] = ascii_file(
        road=with_road(LONG_SECTION_V_RIGHT=None, LONG_SECTION_V_LEFT=None, LONG_SECTION_V_INCREMENT=None),
        channels=["D:long section at v = -1e300,m", "D:long section at v = 0,m", "D:long section at v = 1e300,m"])
    f["opts_border_offset_huge.crg"] = ascii_file(extra="$ROAD_CRG_OPTS\nBORDER_OFFSET_V = 1.7e308\n$\n")
    # Without END_U the rows come from the data: 3 rows 1e308 apart would end beyond the largest double.
    f["increment_overflow.crg"] = ascii_file(road=with_road(REFERENCE_LINE_INCREMENT="1e308", REFERENCE_LINE_END_U=None),
                                             rows=ROWS[:3])
    f["increment_nan.crg"] = ascii_file(road=with_road(REFERENCE_LINE_INCREMENT="NaN"))
    f["end_before_start.crg"] = ascii_file(road=with_road(REFERENCE_LINE_END_U="-4.0"))
    f["huge_declared.crg"] = ascii_file(road=with_road(REFERENCE_LINE_END_U="1e6", REFERENCE_LINE_INCREMENT="1e-12"))
    f["not_whole_increments.crg"] = ascii_file(road=with_road(REFERENCE_LINE_END_U="4.5"))
    f["unknown_key.crg"] = ascii_file(road=with_road(REFERENCE_LINE_INCREMNT="1.0"))
    f["duplicate_key.crg"] = ascii_file().replace("REFERENCE_LINE_END_U = 4.0\n",
                                                  "REFERENCE_LINE_END_U = 4.0\nreference_line_end_u = 4.0\n")
    f["key_without_value.crg"] = ascii_file().replace("REFERENCE_LINE_END_U = 4.0", "REFERENCE_LINE_END_U 4.0")
    f["v_left_mismatch.crg"] = ascii_file(road=with_road(LONG_SECTION_V_LEFT="0.75"))
    f["u_channel_conflict.crg"] = ascii_file(u_line="U:reference line u,m,5.0,1.0")
    f["end_slope_without_channel.crg"] = ascii_file(
        road=with_road(REFERENCE_LINE_START_S="0.01", REFERENCE_LINE_END_S="0.02"))
    f["slope_beyond_one.crg"] = ascii_file(road=with_road(REFERENCE_LINE_START_S="1.5"))
    f["unknown_format.crg"] = ascii_file(fmt="LRXX")
    f["missing_format.crg"] = ascii_file(fmt=None)
    f["kd_bad_line.crg"] = ascii_file(channels=SECTIONS + ["long section 4,m"])
    f["mixed_sections.crg"] = ascii_file(channels=SECTIONS[:2] + ["D:long section at v = 0.5,m"])
    f["missing_section_number.crg"] = ascii_file(channels=SECTIONS[:2] + ["D:long section 4,m"])
    f["duplicate_section_number.crg"] = ascii_file(channels=SECTIONS[:2] + ["D:long section 2,m"])
    f["one_section.crg"] = ascii_file(channels=SECTIONS[:1], rows=[[0.0]] * 5)
    f["sections_too_close.crg"] = ascii_file(
        road=with_road(LONG_SECTION_V_INCREMENT=None),
        channels=["D:long section at v = -0.5,m", "D:long section at v = 0.0,m", "D:long section at v = 0.0000001,m"])
    f["section_unit.crg"] = ascii_file(channels=SECTIONS[:2] + ["D:long section 3,mm"])
    f["phi_unit.crg"] = ascii_file(channels=["D:reference line phi,deg"] + SECTIONS,
                                   rows=[["**unused**"] + r for r in ROWS])
    f["refline_x_channel.crg"] = ascii_file(channels=["D:reference line x,m"] + SECTIONS,
                                            rows=[[0.0] + r for r in ROWS])
    f["slope_missing_value.crg"] = ascii_file(
        channels=["D:reference line slope,m/m"] + SECTIONS,
        rows=[["**unused**"] + ROWS[0]] + [[0.01] + r for r in ROWS[1:3]] + [["*missing*"] + ROWS[3]] +
        [[0.01] + ROWS[4]])
    f["bad_number.crg"] = ascii_file().replace(" 0.0100000", " 0.01x0000", 1)
    f["empty_field.crg"] = ascii_file().replace(" 0.0100000", "          ", 1)
    f["ldfi_narrow_fields.crg"] = ascii_file(fmt="LDFI")
    f["record_too_long.crg"] = ascii_file().replace(" 0.0200000\n", " 0.0200000" + " " * 50 + " 0.0300000\n", 1)
    f["extra_value.crg"] = ascii_file().replace(" 0.0200000\n", " 0.0200000 0.0300000\n", 1)
    f["fewer_rows.crg"] = ascii_file(rows=ROWS[:4])
    f["more_rows.crg"] = ascii_file(rows=ROWS + [ROWS[0]])
    f["one_row.crg"] = ascii_file(road=with_road(REFERENCE_LINE_END_U=None), rows=ROWS[:1])
    f["blank_line_in_data.crg"] = ascii_file().replace(" 0.0200000\n", " 0.0200000\n\n", 1)
    wide = [f"D:long section {i},m" for i in range(1, 11)]
    wide_rows = ascii_rows([[0.001 * i for i in range(10)]] * 5)
    f["row_cut_short.crg"] = (CT + road_block(with_road(LONG_SECTION_V_LEFT="4.0")) + kd_block("LRFI", wide) +
                              "$$$$\n" + wide_rows[:-len(wide_rows.splitlines()[-1]) - 1])
    f["elevation_huge.crg"] = ascii_file(rows=ROWS[:2] + [[0.0, 1.0e7, 0.0]] + ROWS[3:])
    f["all_nan_row.crg"] = ascii_file(rows=ROWS[:2] + [["*missing*"] * 3] + ROWS[3:])
    f["mods_scale_z.crg"] = ascii_file(extra="$ROAD_CRG_MODS\nSCALE_Z_GRID = 2e9\n$\n")
    f["mods_scale_slope.crg"] = ascii_file(extra="$ROAD_CRG_MODS\nscale_slope = 1000\n$\n")
    f["mods_grid_nan_mode.crg"] = ascii_file(extra="$ROAD_CRG_MODS\nGRID_NAN_MODE = 3\n$\n")
    f["mods_refline_offset_z.crg"] = ascii_file(extra="$ROAD_CRG_MODS\nREFLINE_OFFSET_Z = 1e6\n$\n")
    f["mods_refpoint.crg"] = ascii_file(extra="$ROAD_CRG_MODS\nREFPOINT_U = 100.0\n$\n")
    f["mods_unknown.crg"] = ascii_file(extra="$ROAD_CRG_MODS\nSCALE_HEIGHT = 1.0\n$\n")
    f["opts_smoothing.crg"] = ascii_file(extra="$ROAD_CRG_OPTS\nBORDER_SMOOTH_UBEG = 5.0\n$\n")
    f["opts_border_mode_invalid.crg"] = ascii_file(extra="$ROAD_CRG_OPTS\nBORDER_MODE_V = 7\n$\n")
    f["opts_bad_number.crg"] = ascii_file(extra="$ROAD_CRG_OPTS\nBORDER_OFFSET_V = one\n$\n")
    f["duplicate_block.crg"] = ascii_file(extra=road_block(ROAD))
    f["unknown_block.crg"] = ascii_file(extra="$ROAD_CGR\nREFERENCE_LINE_INCREMENT = 1.0\n$\n")
    f["file_reference.crg"] = ascii_file(extra="$ROAD_CRG_FILE\n./other.crg\n$\n")
    f["block_inside_block.crg"] = ascii_file().replace("$KD_DEFINITION\n", "$KD_DEFINITION\n$ROAD_CRG_OPTS\n", 1)
    f["separator_inside_block.crg"] = ascii_file().replace("D:long section 3,m\n$\n", "D:long section 3,m\n", 1)
    f["never_closed.crg"] = CT + "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\n"
    f["text_outside_block.crg"] = ascii_file(extra="REFERENCE_LINE_INCREMENT = 1.0\n")
    f["stray_block_end.crg"] = ascii_file(extra="$\n")
    f["truncated_binary.crg"] = binary_file(cut=7)
    f["binary_extra_record.crg"] = binary_file(extra_bytes=struct.pack(">20f", *([math.nan] * 20)))
    f["binary_padding_not_nan.crg"] = binary_file(pad_value=0.0)
    f["binary_infinite.crg"] = binary_file(rows=[[math.nan] + ROWS[0]] + [[0.0, 0.0, math.inf, 0.0]] +
                                           [[0.0] + r for r in ROWS[2:4]])
    f["binary_phi_nan.crg"] = binary_file(rows=[[math.nan] + r for r in ROWS[:4]])
    f["binary_no_end_u_not_records.crg"] = binary_file(road=with_road(REFERENCE_LINE_END_U=None), cut=4)
    f["binary_nothing_after_header.crg"] = binary_file()[:binary_file().index(b"$$$$\n") + 5]
    return f


def main():
    os.makedirs("broken", exist_ok=True)
    for name, content in files().items():
        with open(os.path.join("broken", name), "wb") as out:
            out.write(content.encode() if isinstance(content, str) else content)


if __name__ == "__main__":
    main()
