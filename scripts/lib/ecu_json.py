#!/usr/bin/env python3
"""The ECU figures as JSON (build/bench/ecu.json), for programs to read.

usage: ecu_json.py OUT.json TARGET:FIRMWARE.elf:LOG [LOG ...] [TARGET:...]

Each TARGET (cortex-m4f, cortex-m3) gets:
  * every "figure <dotted.key> <number>" line of its logs (the images'
    semihosting output: core_bench prints step_instructions.flat and
    step_instructions.route), nested by the dots of the key; so a new figure is
    one more line printed by an image, nothing to change here;
  * flash_code_bytes: the firmware's flash (as footprint.py counts it) less the
    route data linked into it (ROUTE_DATA: symbols of route and map tables),
    so the figure is the code's and does not grow with the route.
"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from footprint import FLASH, sections  # noqa: E402

# Data that is the route's, not the code's (per km in docs/ecu.md).
ROUTE_DATA = re.compile(r"RouteCounts|MapImage|RouteMap|MonitorMap|^bench_route_counts$|^bench_map$")
FIGURE = re.compile(r"^figure\s+([A-Za-z0-9_.]+)\s+(-?[0-9]+(?:\.[0-9]+)?)\s*$")


def route_data_bytes(elf):
    out = subprocess.run(["arm-none-eabi-nm", "-S", "-C", elf], check=True, capture_output=True, text=True).stdout
    total = 0
    for line in out.splitlines():
        parts = line.split(maxsplit=3)
        if len(parts) == 4 and parts[2] in "rRdDvVtT" and ROUTE_DATA.search(parts[3]):
            total += int(parts[1], 16)
    return total


def put(tree, dotted, value):
    keys = dotted.split(".")
    for k in keys[:-1]:
        tree = tree.setdefault(k, {})
    tree[keys[-1]] = value


def figures(log_paths):
    tree = {}
    for path in log_paths:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                m = FIGURE.match(line.strip())
                if m:
                    number = float(m.group(2))
                    put(tree, m.group(1), int(number) if number.is_integer() else number)
    return tree


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out_path = argv[1]
    result = {}
    target = None
    for arg in argv[2:]:
        if arg.count(":") >= 2 and not os.path.exists(arg):
            target, elf, log = arg.split(":", 2)
            entry = result.setdefault(target, {"_logs": []})
            s = sections(elf)
            entry["flash_code_bytes"] = sum(s.get(n, 0) for n in FLASH) - route_data_bytes(elf)
            entry["_logs"].append(log)
        elif target is not None:
            result[target]["_logs"].append(arg)
        else:
            sys.exit(f"ecu_json.py: {arg}: a log before its TARGET:FIRMWARE.elf:LOG")
    for target, entry in result.items():
        logs = entry.pop("_logs")
        for key, value in figures(logs).items():
            entry[key] = value
        if "step_instructions" not in entry:
            sys.exit(f"ecu_json.py: {target}: no step_instructions in {logs}")
    os.makedirs(os.path.dirname(out_path) or ".", exist_ok=True)
    with open(out_path, "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2, sort_keys=True)
        f.write("\n")
    print(json.dumps(result, indent=2, sort_keys=True))


if __name__ == "__main__":
    main(sys.argv)
