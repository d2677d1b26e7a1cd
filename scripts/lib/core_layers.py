#!/usr/bin/env python3
"""Checks the core's folders against docs/architecture.md's layering: the numeric folders
(base, fixed_point, scalar) include nothing above them, and each stage above them includes only
the stages before it (road, model, comfort, limit, monitor). Prints each include that breaks it.

    core_layers.py CORE_INCLUDE_DIR
"""
import pathlib
import re
import sys

NUMERIC = {"base": {"base"}, "fixed_point": {"base", "fixed_point", "scalar"},
           "scalar": {"base", "fixed_point", "scalar"}}
STAGES = ["road", "model", "comfort", "limit", "monitor"]


def allowed(folder):
    if folder in NUMERIC:
        return NUMERIC[folder]
    i = STAGES.index(folder)
    return set(NUMERIC) | set(STAGES[: i + 1])


def main():
    root = pathlib.Path(sys.argv[1]) / "halftruck"
    folders = sorted(p.name for p in root.iterdir() if p.is_dir())
    unknown = [f for f in folders if f not in NUMERIC and f not in STAGES]
    broken = [f"{root / f}: a folder the layering does not know (docs/architecture.md)" for f in unknown]
    for header in sorted(root.glob("*/*.hpp")):
        folder = header.parent.name
        if folder in unknown:
            continue
        for n, line in enumerate(header.read_text().splitlines(), 1):
            m = re.match(r'#include "halftruck/([a-z_]+)/', line)
            if m and m.group(1) not in allowed(folder):
                broken.append(f"{header}:{n}: {folder}/ includes {m.group(1)}/, a later stage")
    top = [p.name for p in root.glob("*.hpp") if p.name != "halftruck.hpp"]
    broken += [f"{root / t}: a header outside the stages' folders" for t in top]
    for b in broken:
        print(b)
    print(f"{len(list(root.glob('*/*.hpp')))} headers in {len(folders)} folders: "
          f"{'layered' if not broken else f'{len(broken)} breaks'}")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
