#!/usr/bin/env python3
"""The figures of docs/performance.md, docs/ecu.md and docs/monitor.md, written by
what measures them (issue 18; docs/testing.md, "Figures written by what measures
them").

Each source of figures is collected into a JSON file under docs/figures/:

  cortex-m4f.json, cortex-m3.json  the ECU images on QEMU (-icount shift=0:
                                   instructions), their flash and RAM
                                   (arm-none-eabi-size), painted and static
                                   stack, the count of no-heap checks
  host.json                        the host tool's deterministic counts: the
                                   demo replay's work and windows, the stretch
                                   limits, limit searches' runs and steps, the
                                   monitor's size on the host
  ecu.json                         the ECU budget (docs/ecu.md): build/bench/ecu.json
                                   of ./scripts/bench ecu --write-docs; the tests check
                                   its steps and RAM against the images' run
  bench.json                       host timings (Google Benchmark, the tool's
                                   wall time): written by ./scripts/bench
                                   --write-docs only, never checked by a test

and the pages' generated sections are rendered from them, between

  <!-- generated: NAME (...) -->  ...  <!-- end generated: NAME -->

usage:
  doc_figures.py ecu   --build build/cortex-m4f --board mps2-an386 [--cpu cortex-m4f] [--logs DIR] [--write]
  doc_figures.py host  --tool build/host/bin/halftruck --core-tests build/host/bin/core_tests [--write]
  doc_figures.py bench --build build/host
  doc_figures.py ecu-bench --json build/bench/ecu.json [--write]
                                   with --write: docs/figures/ecu.json and the pages;
                                   without: what differs from the committed figures
  doc_figures.py render            rewrite every generated section from docs/figures/*.json
  doc_figures.py check-ecu  ...    (the ecu options) fail unless a run gives the committed figures
  doc_figures.py check-host ...    (the host options) the same for the host's, and every
                                   generated section is what the committed figures render

Without --write, `ecu` and `host` print the figures they collect.
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FIGURES = ROOT / "docs" / "figures"
sys.path.insert(0, str(Path(__file__).resolve().parent))
import footprint  # noqa: E402
import stack_usage  # noqa: E402

IMAGES = ["monitor_firmware", "core_selftest", "core_bench", "fixed_rate_loop_test", "systick_test"]
PRESETS = {"cortex-m4f": ("mps2-an386", "M4F", "float"), "cortex-m3": ("mps2-an385", "M3", "fixed")}
REGENERATE = "./scripts/figures"


class FigureError(Exception):
    pass


# ---------------------------------------------------------------- formatting


def n(x):
    """An integer with a thin space between thousands, as the docs write them: 5 224."""
    return f"{int(round(x)):,}".replace(",", " ")


def kib(b):
    return f"{b / 1024:.1f} KiB"


def kilo(x):
    """132 k, 1.6 M."""
    if x >= 1e6:
        return f"{x / 1e6:.1f} M"
    return f"{x / 1e3:.0f} k"


def kmh_down(v):
    """A limit rounded down to 0.1 km/h (a printed limit is itself comfortable)."""
    return f"{math.floor(v * 10 + 1e-9) / 10:.1f}"


def limit_text(limit):
    if limit["status"] == "below_range":
        return "below 5 km/h"
    if limit["status"] == "above_range":
        return "above 150 km/h"
    return kmh_down(limit["limit_kmh"]) + " km/h"


def ms_or_s(seconds):
    return f"{seconds:.2f} s" if seconds >= 0.1 else f"{seconds * 1e3:.2g} ms"


# ---------------------------------------------------------------- the ECU


def run_image(build, board, image, logs):
    """The image's console, from the log its ctest wrote (tests/target/CMakeLists.txt)
    or from a run of our own under QEMU with -icount shift=0,sleep=off."""
    elf = Path(build) / "bin" / f"{image}.elf"
    if logs:
        log = Path(logs) / f"{image}.log"
        if log.exists() and log.stat().st_mtime >= elf.stat().st_mtime:
            return log.read_text()
    r = subprocess.run(["qemu-system-arm", "-M", board, "-nographic", "-monitor", "none", "-serial", "none",
                        "-icount", "shift=0,sleep=off", "-semihosting-config", "enable=on,target=native",
                        "-kernel", str(elf)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=900)  # semihosting writes to QEMU's stderr
    if r.returncode != 0:
        raise FigureError(f"{elf} exited {r.returncode} under QEMU:\n{r.stdout}")
    return r.stdout


def find(pattern, text, what, cast=float):
    m = re.search(pattern, text, re.M)
    if not m:
        raise FigureError(f"{what}: no line matching {pattern!r} in:\n{text}")
    return cast(m.group(1)) if m.lastindex == 1 else tuple(cast(g) for g in m.groups())


def painted(text, image):
    return find(r"stack: (\d+) bytes used at most", text, image, int)


def ecu_figures(build, board, logs=None):
    build = Path(build)
    f = {"compiler": subprocess.run(["arm-none-eabi-gcc", "--version"], capture_output=True,
                                    text=True).stdout.splitlines()[0],
         "qemu": subprocess.run(["qemu-system-arm", "--version"], capture_output=True,
                                text=True).stdout.splitlines()[0]}
    out = {img: run_image(build, board, img, logs) for img in IMAGES}
    for img in IMAGES:
        if img != "core_bench" and not re.search(r"^PASS$", out[img], re.M):
            raise FigureError(f"{img} did not pass:\n{out[img]}")

    b = out["core_bench"]
    f["step_instructions"] = {
        "hump": find(r"^model step, nonlinear, over a 0.06 m x 10 m hump:\s+(\d+)", b, "core_bench", int),
        "profile": find(r"^model step, nonlinear, 100 m recorded profile:\s+(\d+)", b, "core_bench", int),
        "flat_nonlinear": find(r"^model step, nonlinear, flat road:\s+(\d+)", b, "core_bench", int),
        "flat_small_angle": find(r"^model step, nonlinear but small angle, flat road:\s+(\d+)", b, "core_bench",
                                 int),
        "flat_linear": find(r"^model step, linear, flat road:\s+(\d+)", b, "core_bench", int),
        # A truck whose struts mount below the CG and whose comfort point is off it: the products
        # the spec's truck leaves out (exactly zero for it).
        "flat_offsets": find(r"^model step, nonlinear, flat road, offsets from CG:\s+(\d+)", b, "core_bench",
                             int),
        "scored_hump": find(r"^scored step \(model \+ running RMS\), hump:\s+(\d+)", b, "core_bench", int),
        # The hump's step with ISO 2631-1's Wk and its measures fed (issue 12's bar: at most 15 % more).
        "weighted_hump": find(r"^the same with ISO 2631-1's Wk and its measures:\s+(\d+)", b, "core_bench", int),
        # The step over the firmware's route in flash, level and on a 2 % grade (issue 11's goal).
        "route": find(r"^figure step_instructions\.route (\d+)$", b, "core_bench", int),
        "route_graded": find(r"^figure step_instructions\.route_graded (\d+)$", b, "core_bench", int),
    }

    m = out["monitor_firmware"]
    mean, worst = find(r"instructions per monitor tick: mean (\d+), worst (\d+)", m, "monitor_firmware", int)
    ram, route = find(r"monitor RAM (\d+) bytes; route in flash (\d+) bytes", m, "monitor_firmware", int)
    ticks, overruns = find(r"ticks (\d+), overruns (\d+)", m, "monitor_firmware", int)
    budget = find(r"\(budget (\d+) model steps\)", m, "monitor_firmware", int)
    # The same drive again with the route's comfort-limit map attached (the search idle).
    map_mean, map_worst, map_b = find(r"instructions per monitor tick with the map: mean (\d+), worst (\d+); "
                                      r"map in flash (\d+) bytes", m, "monitor_firmware", int)
    f["firmware"] = {"tick_mean": mean, "tick_worst": worst, "monitor_ram_b": ram, "route_b": route,
                     "map_tick_mean": map_mean, "map_tick_worst": map_worst, "map_b": map_b,
                     "ticks": ticks, "overruns": overruns, "budget_steps": budget,
                     "predicted_ppm": find(r"predicted acceleration every 0.5 s: worst ([0-9.]+) ppm", m,
                                           "monitor_firmware")}

    s = out["core_selftest"]
    f["selftest"] = {
        "hump_ppm": find(r"half-sine 0.06 m x 10 m at 30 km/h: worst sample ([0-9.]+) ppm", s, "core_selftest"),
        "liftoff_ppm": find(r"half-sine 0.1 m x 1 m at 60 km/h: worst sample ([0-9.]+) ppm", s, "core_selftest"),
        "profile_ppm": find(r"recorded profile at 40 km/h: worst sample ([0-9.]+) ppm", s, "core_selftest"),
        "limit_kmh": find(r"comfort limit of the gentle hump: ([0-9.]+) km/h", s, "core_selftest"),
    }

    loop = out["fixed_rate_loop_test"]
    rows = []
    for line in loop.splitlines():
        r = re.match(r"ok\s+(.*?): (\d+) steps in (\d+) ticks, (\d+) overruns \(want \d+\), (\d+) ticks skipped "
                     r"\(want \d+\), worst step (\d+) us", line)
        if r:
            rows.append({"app": r.group(1), "steps": int(r.group(2)), "ticks": int(r.group(3)),
                         "overruns": int(r.group(4)), "skipped": int(r.group(5)), "worst_us": int(r.group(6))})
    if len(rows) != 4:
        raise FigureError(f"fixed_rate_loop_test: expected 4 runs, found {len(rows)}:\n{loop}")
    f["loop"] = rows

    images = {}
    for img in IMAGES:
        sizes = footprint.sections(str(build / "bin" / f"{img}.elf"))
        image_dir = build / "tests" / "target" / "CMakeFiles" / f"{img}.dir"
        frames, names, qualifiers, edges = stack_usage.read_graph(image_dir)
        if "reset_handler" not in frames:
            raise FigureError(f"{img}: no call graph in {image_dir} (built without -fcallgraph-info?)")
        chain = stack_usage.deepest("reset_handler", frames, edges)[0]
        images[img] = {
            "flash_b": sum(sizes.get(k, 0) for k in footprint.FLASH),
            "data_b": sizes.get(".data", 0), "bss_b": sizes.get(".bss", 0), "stack_b": sizes.get(".stack", 0),
            "painted_b": painted(out[img], img),
            "static_b": chain,
            "interrupt_b": frames["systick_handler"] if "systick_handler" in frames else None,
        }
    f["images"] = images
    # Without the benchmark's image, which a build has only while ./scripts/bench ecu configures it
    # with its data: the figure is the test build's, whatever ran in the build directory before.
    listed = subprocess.run(["ctest", "-N", "-R", "_has_no_heap_or_exceptions$", "-E", "^monitor_bench_"],
                            cwd=build, capture_output=True, text=True).stdout
    f["no_heap_tests"] = find(r"Total Tests: (\d+)", listed, "ctest -N", int)
    return f


# ---------------------------------------------------------------- the host


def tool_json(tool, args, cwd):
    r = subprocess.run([tool] + args + ["--json"], capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        raise FigureError(f"halftruck {' '.join(args)}: exit {r.returncode}: {r.stderr}")
    return json.loads(r.stdout)


def limit_figures(j):
    return {"limit_kmh": j["limit_kmh"], "status": j["status"], "runs": j["runs"], "steps": j["steps"]}


def route_stretches(route_csv):
    """The stretches `road compose` wrote as comments: (from, to, segment)."""
    out = []
    for line in Path(route_csv).read_text().splitlines():
        m = re.match(r"# ([0-9.]+) ([0-9.]+): (.*)$", line)
        if m:
            out.append((float(m.group(1)), float(m.group(2)), m.group(3)))
    return out


def cut(route_csv, from_m, to_m, out):
    rows = ["distance_m,elevation_m"]
    for line in Path(route_csv).read_text().splitlines():
        if not line or not line[0].isdigit():
            continue
        x = float(line.split(",")[0])
        if from_m - 1e-9 <= x <= to_m + 1e-9:
            rows.append(line)
    Path(out).write_text("\n".join(rows) + "\n")


STRETCH_NAMES = [
    ("iso8608 A", "ISO 8608 class A, 400 m, seed 1"),
    ("bump 0.06", "hump 0.06 × 10 m"),
    ("bump 0.08", "speed bump 0.08 × 3.5 m"),
    ("pothole", "pothole 4 cm × 1.2 m"),
    ("file ../roads/belgian", "Belgian block, 10 m, enveloped 0.25 m"),
    ("iso8608 B", "ISO 8608 class B, 300 m, seed 2"),
    ("trapezoid", "plateau 0.05 × 6 m, ramps 1.5 m"),
]


def host_figures(tool, core_tests):
    tool = str(Path(tool).resolve())
    f = {}
    with tempfile.TemporaryDirectory(prefix="halftruck-figures-") as tmp:
        route = str(ROOT / "data" / "routes" / "demo_route.csv")
        drive = str(ROOT / "data" / "routes" / "demo_drive.csv")
        keys = ("total_steps", "ticks", "windows_searched", "worst_window_steps", "sustained_speed_kmh",
                "seconds_limit_not_ready", "budget_steps_per_tick", "warnings", "duration_s")
        replay = {}
        for scalar in ("double", "float", "fixed"):
            j = tool_json(tool, ["replay", "--truck", "damped", "--road-file", route, "--drive", drive, "--scalar",
                                 scalar], tmp)
            replay[scalar] = {k: j[k] for k in keys}
        f["replay"] = replay
        # Every window's whole sweep (--search full: each window searched once, the
        # limits a map holds): what the monitor's coarser search costs in accuracy.
        j = tool_json(tool, ["replay", "--truck", "damped", "--road-file", route, "--drive", drive, "--search", "full",
                             "--windows", f"{tmp}/windows.csv"], tmp)
        f["replay_full"] = {k: j[k] for k in keys}
        windows = []
        lines = Path(f"{tmp}/windows.csv").read_text().splitlines()  # --search full: each window once
        head = lines[0].split(",")
        for line in lines[1:]:
            w = dict(zip(head, line.split(",")))
            windows.append({"from_m": float(w["from_m"]), "to_m": float(w["to_m"]),
                            "apply_from_m": float(w["apply_from_m"]), "apply_to_m": float(w["apply_to_m"]),
                            "limit_kmh": float(w["limit_kmh"]), "status": w["status"], "steps": int(w["steps"])})
        searched = [w for w in windows if w["steps"] > 0]
        f["windows"] = {"count": len(windows), "level": len(windows) - len(searched), "searched": len(searched),
                        "mean_steps": sum(w["steps"] for w in searched) / max(1, len(searched)),
                        "max_steps": max((w["steps"] for w in searched), default=0)}
        stretches = []
        for from_m, to_m, segment in route_stretches(route):
            if segment.startswith("flat"):
                continue
            name = next((label for key, label in STRETCH_NAMES if segment.startswith(key)), segment)
            cut(route, from_m, to_m, f"{tmp}/stretch.csv")
            alone = limit_figures(tool_json(tool, ["limit", "--truck", "damped", "--road-file",
                                                   f"{tmp}/stretch.csv"], tmp))
            applying = [w for w in searched if w["apply_from_m"] <= to_m and w["apply_to_m"] >= from_m]
            lowest = min(applying, key=lambda w: w["limit_kmh"]) if applying else None
            row = {"name": name, "from_m": from_m, "to_m": to_m, "alone": alone,
                   "monitor_kmh": lowest["limit_kmh"] if lowest else None,
                   "monitor_status": lowest["status"] if lowest else None, "windows": len(applying)}
            if lowest:
                # The lowest window as the monitor sees it, searched alone with the spec's
                # search: from 8 m before its start (its run-up) to its end, on its run-up
                # grade, its last grade continued (monitor.md, "Grades").
                cut(route, lowest["from_m"] - 8.0, lowest["to_m"], f"{tmp}/window.csv")
                row["window"] = {"from_m": lowest["from_m"], "to_m": lowest["to_m"],
                                 "alone": limit_figures(tool_json(tool, ["limit", "--truck", "damped", "--road-file",
                                                                         f"{tmp}/window.csv", "--follow-grade"],
                                                                  tmp))}
            stretches.append(row)
        f["stretches"] = stretches

        # The limit searches of performance.md (host-sim/bench/limit_bench.cpp's cases).
        subprocess.run([tool, "road", "iso8608", "--class", "A", "--length-m", "200", "--seed", "1", "--out",
                        f"{tmp}/iso_a.csv"], check=True, capture_output=True, cwd=tmp)
        searches = {}
        for key, args in [
            ("paper_trapezoid", ["--road", "trapezoid:height=0.1,length=0.3,ramp=0.1"]),
            ("paper_half_sine_10cm", ["--road", "half-sine:height=0.1,length=1"]),
            ("paper_half_sine_5cm", ["--road", "half-sine:height=0.05,length=1"]),
            ("damped_hump", ["--truck", "damped", "--road", "half-sine:height=0.06,length=10"]),
            ("damped_iso_a_200m", ["--truck", "damped", "--road-file", f"{tmp}/iso_a.csv"]),
        ]:
            searches[key] = limit_figures(tool_json(tool, ["limit"] + args, tmp))
        f["limit_searches"] = searches

        r = subprocess.run([core_tests, "--gtest_filter=ComfortMonitor.*FitsIn8KiB"], capture_output=True,
                           text=True)
        f["host_monitor_b"] = {
            "float": find(r"sizeof\(ComfortMonitor<float>\) = (\d+) bytes", r.stdout, "core_tests", int),
            "fixed": find(r"sizeof\(ComfortMonitor<fixed>\) = (\d+) bytes", r.stdout, "core_tests", int),
        }
    return f


# ---------------------------------------------------------------- timings


BENCH_FILES = ["halftruck_bench", "halftruck_limit_bench", "halftruck_replay_bench"]


def bench_figures(build):
    """Google Benchmark's JSON (./scripts/bench writes build/host/NAME.json) and the
    tool's wall time for a few commands."""
    build = Path(build)
    f = {"date": datetime.date.today().isoformat(), "cores": os.cpu_count(),
         "compiler": subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0],
         "cpu": next((l.split(":", 1)[1].strip() for l in Path("/proc/cpuinfo").read_text().splitlines()
                      if l.startswith("model name")), platform.processor())}
    runs = {}
    for name in BENCH_FILES:
        data = json.loads((build / f"{name}.json").read_text())
        f.setdefault("load_average", round(data.get("context", {}).get("load_avg", [0.0])[0], 1))
        for b in data["benchmarks"]:
            unit = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[b.get("time_unit", "ns")]
            runs[b["name"].split("/")[0]] = {"seconds": b["real_time"] * unit,
                               **{k: v for k, v in b.items() if k in ("steps_per_s", "realtime_factor")}}
    f["benchmarks"] = runs
    tool = str((build / "bin" / "halftruck").resolve())
    with tempfile.TemporaryDirectory(prefix="halftruck-bench-") as tmp:
        def wall(args):
            t0 = time.monotonic()
            subprocess.run([tool] + args, check=True, capture_output=True, cwd=tmp)
            return time.monotonic() - t0
        route = str(ROOT / "data" / "routes" / "demo_route.csv")
        drive = str(ROOT / "data" / "routes" / "demo_drive.csv")
        replay = ["replay", "--truck", "damped", "--road-file", route, "--drive", drive]
        f["replay_s"] = wall(replay)
        f["replay_with_log_s"] = wall(replay + ["--out", f"{tmp}/log.csv"])
        f["paper_s"] = wall(["paper", "--out-dir", tmp])
        f["parity_s"] = wall(["parity"])
    return f


# ---------------------------------------------------------------- the sections


def load(name):
    path = FIGURES / f"{name}.json"
    if not path.exists():
        raise FigureError(f"{path} is missing: regenerate with {REGENERATE}")
    return json.loads(path.read_text())


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def sections():
    m4, m3, host, bench = load("cortex-m4f"), load("cortex-m3"), load("host"), load("bench")
    ecu = {"M4F": m4, "M3": m3}
    s = {}
    B = bench["benchmarks"]

    # ---- performance.md
    s["perf-bench-machine"] = (
        f"Host figures measured with `./scripts/bench --write-docs` (Google Benchmark, optimised `host` build, "
        f"RelWithDebInfo, {bench['compiler']}) on {bench['date']}, {bench['cores']} cores of an {bench['cpu']} "
        f"at a load average of {bench['load_average']:g}"
        f"{' (other builds running)' if bench['load_average'] >= 1.5 else ''}; they move by 20 % and more from "
        "run to run on a shared machine, so no test checks them. The counts beside "
        "them (runs, model steps, windows) and every ECU figure are checked by the tests against a run "
        f"(docs/testing.md); `{REGENERATE}` writes them.")
    steps = [("BM_NonlinearHalfSine", "non-linear model, half-sine bump 0.2 m × 1 m at 30 km/h (wheels leave the road)"),
             ("BM_NonlinearHalfSineFloat", "the same in float (`--scalar float`)"),
             ("BM_NonlinearHalfSineFixed", "the same in fixed point (`--scalar fixed`; `BM_NonlinearHalfSineFixed`)"),
             ("BM_LinearHalfSineFixed", "linear model in fixed point (`BM_LinearHalfSineFixed`)"),
             ("BM_LinearHalfSine", "linear model, same bump"),
             ("BM_NonlinearProfile", "non-linear model, 200 m recorded profile (4001 evenly spaced samples) at 72 km/h")]
    s["perf-model-steps"] = table(
        ["case", "steps per second", "one 10 s run at 1 ms"],
        [(label, f"{B[k]['steps_per_s'] / 1e6:.1f} M", ms_or_s(B[k]["seconds"])) for k, label in steps])
    searches = [("BM_LimitPaperTrapezoid", "paper_trapezoid", "paper truck, trapezoid 0.1 m × 0.3 m"),
                ("BM_LimitPaperHalfSine10cm", "paper_half_sine_10cm", "paper truck, half-sine 0.1 m × 1 m"),
                ("BM_LimitPaperHalfSine5cm", "paper_half_sine_5cm", "paper truck, half-sine 0.05 m × 1 m"),
                ("BM_LimitDampedGentleHump", "damped_hump", "damped truck, half-sine 0.06 m × 10 m"),
                ("BM_LimitDampedIsoClassA200m", "damped_iso_a_200m",
                 "damped truck, 200 m ISO 8608 class A (seed 1, 5 cm spacing)")]
    s["perf-limit-search"] = table(
        ["case", "time", "runs", "model steps", "limit"],
        [(label, ms_or_s(B[b]["seconds"]), n(host["limit_searches"][h]["runs"]),
          n(host["limit_searches"][h]["steps"]), limit_text(host["limit_searches"][h]))
         for b, h, label in searches])

    rows = []
    for name in IMAGES:
        what = {"monitor_firmware": "`monitor_firmware` (the product: monitor at 1 kHz over a route in flash)"}.get(
            name, f"`{name}`")
        for cpu, f in ecu.items():
            i = f["images"][name]
            scalar = PRESETS["cortex-m4f" if cpu == "M4F" else "cortex-m3"][2]
            ram = i["data_b"] + i["bss_b"] + i["stack_b"]
            static = f"{n(i['static_b'])} B" + (" + an interrupt" if i["interrupt_b"] is not None else "")
            rows.append((what, f"{cpu}, {scalar}", kib(i["flash_b"]),
                         f"{kib(ram)} ({n(i['data_b'])} + {n(i['bss_b'])} + {n(i['stack_b'])} B)",
                         f"{n(i['painted_b'])} B", static))
            what = f"`{name}`"
    s["perf-images"] = table(["image", "target", "flash", "RAM (data + bss + stack)", "stack measured (painted)",
                              "deepest chain by -fstack-usage"], rows)
    above = [f"`{name}` {cpu}" for name in IMAGES for cpu, f in ecu.items()
             if f["images"][name]["static_b"] > f["images"][name]["painted_b"]]
    below = [f"`{name}` {cpu}" for name in IMAGES for cpu, f in ecu.items()
             if f["images"][name]["static_b"] <= f["images"][name]["painted_b"]]
    s["perf-stack-which"] = (
        "Which is which: the painted figure is what the image's own run used, so it is a lower bound on that "
        "image's worst case; the -fstack-usage chain is the deepest chain of frames the call graph holds, taken "
        "by the run or not, without the frames of newlib and libgcc and without indirect calls, so it bounds "
        "nothing either way. The chain lies above the painted figure on "
        + (", ".join(above) if above else "no image")
        + " (a path the run does not take at its deepest), at or below it on "
        + (", ".join(below) if below else "no image") + " (library frames it does not count).")
    fw4, fw3 = m4["firmware"], m3["firmware"]
    s["perf-monitor-ram"] = (
        f"In the firmware's RAM the monitor itself is {n(fw4['monitor_ram_b'])} B (M4F, float) and "
        f"{n(fw3['monitor_ram_b'])} B (M3, fixed: 64-bit sums of squares); the rest of `.bss` is the test's digest "
        f"and platform, and 4 KiB is the stack reserve, of which it uses {n(m4['images']['monitor_firmware']['painted_b'])} B "
        f"(M4F) and {n(m3['images']['monitor_firmware']['painted_b'])} B (M3). Its route (100 m at 5 cm, 16-bit "
        f"counts) is {n(fw4['route_b'])} B of flash.")
    kinds = [("flat_nonlinear", "model step, non-linear, flat road"),
             ("flat_offsets", "the same, struts mounted 0.3 m below the CG, comfort point at (2, 0.5) m"),
             ("flat_small_angle", "model step, non-linear but small angle, flat road"),
             ("flat_linear", "model step, linear, flat road"),
             ("hump", "model step, non-linear, 0.06 m × 10 m half-sine hump"),
             ("profile", "model step, non-linear, 100 m recorded profile at 5 cm"),
             ("scored_hump", "scored step (model + running RMS), hump"),
             ("weighted_hump", "the hump's step with ISO 2631-1's Wk weighting and its measures")]
    s["perf-step-instructions"] = table(
        ["step, road", "Cortex-M4F (float, FPU)", "Cortex-M3 (fixed point)"],
        [(label, n(m4["step_instructions"][k]), n(m3["step_instructions"][k])) for k, label in kinds])
    def wk_share(f, base):
        i = f["step_instructions"]
        return 100.0 * (i["weighted_hump"] - i["hump"]) / i[base]
    i4, i3 = m4["step_instructions"], m3["step_instructions"]
    s["perf-wk-cost"] = (
        f"ISO 2631-1's Wk weighting and its measures (aw, the 1 s running RMS for MTVV, VDV, the peak) add "
        f"{n(i4['weighted_hump'] - i4['hump'])} instructions to the hump's step on the M4F "
        f"({wk_share(m4, 'hump'):.1f} %) and {n(i3['weighted_hump'] - i3['hump'])} on the M3 "
        f"({wk_share(m3, 'hump'):.1f} %); against the step over the firmware's route, "
        f"{wk_share(m4, 'route'):.1f} % and {wk_share(m3, 'route'):.1f} % (issue 12's bar: 15 %).")
    s["perf-monitor-tick"] = (
        f"Per monitor tick (`monitor_firmware`, 1 kHz, budget {fw4['budget_steps']} model steps a tick, "
        f"{n(fw4['ticks'])} ticks of the drive in `tests/target/monitor_app.hpp`): M4F mean {n(fw4['tick_mean'])}, "
        f"worst {n(fw4['tick_worst'])} instructions; M3 mean {n(fw3['tick_mean'])}, worst {n(fw3['tick_worst'])}. "
        + ("No overrun on the emulator (1 GHz of instructions). " if fw4["overruns"] == 0 and fw3["overruns"] == 0
           else f"Overruns on the emulator (1 GHz of instructions): {fw4['overruns']} and {fw3['overruns']}. ")
        + "On real parts "
        "a 1 ms tick is 168 000 cycles on a 168 MHz M4F and 72 000 on a 72 MHz M3: "
        + fits(fw4, 168000, "M4F") + "; " + fits(fw3, 72000, "M3") + ".")
    s["perf-goals"] = goals(m4, m3)
    rp = host["replay"]
    s["perf-replay"] = table(
        ["scalar", "wall time", "real-time factor", "model steps", "windows searched", "steps per window (mean)"],
        [(scalar, f"{B[bm]['seconds']:.2f} s", f"{B[bm]['realtime_factor']:.0f}", kilo(rp[scalar]["total_steps"]),
          n(rp[scalar]["windows_searched"]),
          kilo((rp[scalar]["total_steps"] - rp[scalar]["ticks"]) / rp[scalar]["windows_searched"]))
         for scalar, bm in [("double", "BM_ReplayDemoDouble"), ("float", "BM_ReplayDemoFloat"),
                            ("fixed", "BM_ReplayDemoFixed")]])
    d, full = rp["double"], host["replay_full"]
    s["perf-replay-costs"] = (
        f"Writing the per-tick log (`--out`, {n(d['ticks'])} rows) adds about "
        f"{max(0.0, bench['replay_with_log_s'] - bench['replay_s']):.1f} s (the tool's wall time with and without it). "
        f"One window's whole sweep costs at worst {kilo(full['worst_window_steps'])} steps (every sweep speed "
        f"comfortable on a road that is not level), which at the default budget of {full['budget_steps_per_tick']} "
        f"steps a tick keeps the look-ahead ahead of the truck up to {full['sustained_speed_kmh']:.0f} km/h at worst "
        f"(`--search full`); the speed band, the default, keeps up to {d['sustained_speed_kmh']:.0f} km/h "
        "(`sustained_speed_kmh`); see [monitor.md](monitor.md).")
    s["perf-commands"] = (
        f"`halftruck paper` (every case of the spec's section 12, the ablation, six plots): {bench['paper_s']:.1f} s. "
        f"`halftruck parity` (58 runs in each of three scalars): {bench['parity_s']:.0f} s.")

    # ---- ecu.md
    s["ecu-no-heap"] = (
        f"{m4['no_heap_tests']} images × 2 targets, {m4['no_heap_tests'] + m3['no_heap_tests']} such tests.")
    st4, st3 = m4["selftest"], m3["selftest"]

    def fixed_cell(ppm):
        return "equal" if ppm == 0 else f"{ppm:g} ppm (not bit for bit)"
    s["ecu-selftest"] = table(
        ["case", "bar float (M4F)", "Cortex-M4F, float", "bar fixed (M3)", "Cortex-M3, fixed"],
        [("damped truck, half-sine 0.06 m × 10 m at 30 km/h, every wheel in contact: the comfort-point "
          "acceleration every 0.1 s", "10 ppm of the peak", f"{st4['hump_ppm']:.1f} ppm", "bit for bit",
          fixed_cell(st3["hump_ppm"])),
         ("paper truck, half-sine 0.1 m × 1 m at 60 km/h, wheels off the road, bump stops: the same",
          "2 % of the peak (the float parity bar where the dynamics amplify rounding)", f"{st4['liftoff_ppm']:.1f} ppm",
          "bit for bit", fixed_cell(st3["liftoff_ppm"])),
         ("damped truck, 20 m recorded profile (5 cm spacing, integer-generated unevenness) at 40 km/h: the same",
          "10 ppm of the peak", f"{st4['profile_ppm']:.1f} ppm", "bit for bit", fixed_cell(st3["profile_ppm"])),
         ("the comfort-limit search on the gentle hump, in slices of 1000 steps", "equal",
          f"{st4['limit_kmh']:g} km/h", "equal", f"{st3['limit_kmh']:g} km/h")])
    s["ecu-firmware"] = table(
        ["check", "Cortex-M4F, float", "Cortex-M3, fixed"],
        [("events (warning on at x = 14.1 m, before the hump; off after it), at the same ticks", "equal",
          "equal, positions to the bit"),
         ("limit ahead every 0.5 s", "equal", "equal"),
         ("predicted acceleration every 0.5 s",
          f"{fw4['predicted_ppm']:.1f} ppm of the peak (bar 10 ppm: the compilers' float code; the core's own "
          "sine and cosine on both)",
          "bit for bit" if fw3["predicted_ppm"] == 0 else f"{fw3['predicted_ppm']:g} ppm"),
         ("model steps and windows searched", "equal", "equal"),
         ("ticks, overruns", f"{n(fw4['ticks'])}, {fw4['overruns']}", f"{n(fw3['ticks'])}, {fw3['overruns']}"),
         ("instructions per tick, mean / worst", f"{n(fw4['tick_mean'])} / {n(fw4['tick_worst'])}",
          f"{n(fw3['tick_mean'])} / {n(fw3['tick_worst'])}"),
         (f"the same with the route's map in flash ({n(fw4['map_b'])} B), mean / worst",
          f"{n(fw4['map_tick_mean'])} / {n(fw4['map_tick_worst'])}",
          f"{n(fw3['map_tick_mean'])} / {n(fw3['map_tick_worst'])}"),
         ("the monitor's RAM", f"{n(fw4['monitor_ram_b'])} B", f"{n(fw3['monitor_ram_b'])} B")])
    loop_rows = []
    for r4, r3 in zip(m4["loop"], m3["loop"]):
        same = all(r4[k] == r3[k] for k in ("steps", "ticks", "overruns", "skipped"))
        worst = (f"{n(r4['worst_us'])} µs" if r4["worst_us"] == r3["worst_us"]
                 else f"{n(r4['worst_us'])} µs (M4F, float), {n(r3['worst_us'])} µs (M3, fixed)")
        cells = (r4["steps"], r4["ticks"], r4["overruns"], r4["skipped"]) if same else tuple(
            f"{r4[k]} / {r3[k]}" for k in ("steps", "ticks", "overruns", "skipped"))
        loop_rows.append((r4["app"],) + cells + (worst,))
    s["ecu-loop"] = table(["app", "steps", "ticks", "overruns", "skipped ticks", "worst step"], loop_rows)
    s["ecu-loop-core"] = (
        f"The core's step takes about {n(m4['loop'][3]['worst_us'] * 1000)} and "
        f"{n(m3['loop'][3]['worst_us'] * 1000)} instructions there (its worst step, to the microsecond: at 1 ns "
        "per instruction), far inside a 1 ms tick.")
    i4, i3 = m4["step_instructions"], m3["step_instructions"]
    s["ecu-step-costs"] = (
        f"On the M4F a model step costs {n(i4['flat_linear'])} (linear) to {n(i4['flat_nonlinear'])} (non-linear) "
        f"instructions on a flat road, {n(i4['hump'])} over the half-sine hump and {n(i4['profile'])} on the "
        f"recorded profile; on the M3, in fixed point, {n(i3['flat_linear'])} to {n(i3['flat_nonlinear'])} on a flat "
        f"road, {n(i3['hump'])} and {n(i3['profile'])} (`core_bench`, the table in [performance.md](performance.md)).")

    s.update(budget_sections(m4, m3, load("ecu")))

    # ---- monitor.md
    w = host["windows"]
    s["monitor-demo-windows"] = (
        f"At worst (every sweep speed comfortable on a road that is not level) one window's whole sweep takes "
        f"{kilo(full['worst_window_steps'])} steps; on the demo route {w['level']} of its {w['count']} windows are "
        f"level and need none, the other {w['searched']} take {kilo(w['mean_steps'])} on average and "
        f"{kilo(w['max_steps'])} at most (`halftruck replay --search full ... --windows windows.csv`).")
    notready = d["seconds_limit_not_ready"]
    s["monitor-not-ready"] = (
        f"On the demo drive it lasts {notready:.1f} s" + (
            ": the first windows are searched before the truck, pulling away from rest, reaches them."
            if notready < 0.05 else "."))
    srows = []
    for r in host["stretches"]:
        mon = "—" if r["monitor_kmh"] is None else (
            f"below 5 ({r['monitor_kmh']:.1f})" if r["monitor_status"] == "below_range"
            else kmh_down(r["monitor_kmh"]))
        alone = r["alone"]
        alone_text = "below 5" if alone["status"] == "below_range" else kmh_down(alone["limit_kmh"])
        srows.append((r["name"], f"{r['from_m']:g}-{r['to_m']:g}", alone_text, mon, r["windows"]))
    s["monitor-stretches"] = table(["stretch", "m", "`halftruck limit`, km/h", "monitor, km/h",
                                    "windows applying"], srows)
    found = [r for r in host["stretches"] if r["alone"]["status"] == "found" and r["monitor_kmh"] is not None]
    worst = max(found, key=lambda r: abs(r["alone"]["limit_kmh"] - r["monitor_kmh"]))
    rest = [r for r in found if r is not worst]
    spread = max(abs(r["alone"]["limit_kmh"] - r["monitor_kmh"]) for r in rest) if rest else 0.0
    win = worst["window"]
    diff_search = abs(win["alone"]["limit_kmh"] - worst["monitor_kmh"])
    ends_inside = worst["from_m"] < win["to_m"] < worst["to_m"]
    s["monitor-stretch-spread"] = (
        f"Within {math.ceil(spread * 100 - 1e-9) / 100:.2f} km/h everywhere but the {worst['name'].split(',')[0]}, "
        f"where the monitor's lowest window ({win['from_m']:g} to {win['to_m']:g} m) gives "
        f"{kmh_down(worst['monitor_kmh'])} km/h and `halftruck limit --follow-grade` on that window alone (cut "
        f"from 8 m before its start, as below) {limit_text(win['alone'])}: "
        + ("the window, not the monitor's coarser search, makes the difference"
           if diff_search <= 0.5 else "the monitor's coarser search makes the difference")
        + (f". The window ends on the stretch ({win['to_m']:g} m, the stretch at {worst['to_m']:g} m): seen alone it "
           "continues its last 8 m's grade instead of coming down where the road does" if ends_inside else "")
        + ".")
    W, Bsteps, f_hz = full["worst_window_steps"], full["budget_steps_per_tick"], 1000
    hop = 30.0
    s["monitor-keeps-up"] = (
        f"One window's whole sweep at worst, W = {kilo(W)} steps, at the spare budget B − 1 steps "
        f"a tick at f = {f_hz} ticks a second takes W / ((B − 1) f) = {W / ((Bsteps - 1) * f_hz):.1f} s with "
        f"B = {Bsteps}, in which the truck must not cover more than a hop: speed ≤ hop × (B − 1) × f / W = "
        f"{hop * (Bsteps - 1) * f_hz / W * 3.6:.0f} km/h at worst (`sustained_speed_kmh` of `replay --search full`: "
        f"{full['sustained_speed_kmh']:.0f} km/h; with the speed band, the default, `replay` reports "
        f"{d['sustained_speed_kmh']:.0f} km/h: a band search asks only about the speeds around the truck's). On real "
        f"roads windows cost {w['mean_steps'] / W:.2f} of the worst, level windows nothing (the demo route: "
        f"{kilo(w['mean_steps'])} steps per searched window), and the ring runs up to 415 m ahead while the truck "
        "is slow, so short stretches faster than the worst-case speed are covered too;")
    s["monitor-memory"] = (
        f"**{n(fw4['monitor_ram_b'])} bytes** in float on the Cortex-M4F, **{n(fw3['monitor_ram_b'])} bytes** in "
        f"fixed point on the Cortex-M3 (its sums of squares are 64-bit); {n(host['host_monitor_b']['float'])} and "
        f"{n(host['host_monitor_b']['fixed'])} bytes on the x86-64 host, where a static_assert and a test keep both "
        "within 8 KiB.")
    steps_a_tick4 = m4.get("golden_steps", 0) / fw4["ticks"] if fw4["ticks"] else 0
    s["monitor-on-ecu"] = (
        f"It matches the host's run of the same application: "
        + ("bit for bit" if fw3["predicted_ppm"] == 0 else f"within {fw3['predicted_ppm']:g} ppm")
        + f" in fixed point on the Cortex-M3, within {math.ceil(fw4['predicted_ppm'] * 10) / 10:g} ppm (same events, "
        f"same limits) in float on the Cortex-M4F. Its calibration budgets {fw4['budget_steps']} model steps a tick, "
        f"not the host's {d['budget_steps_per_tick']}: a tick then costs on average {n(fw4['tick_mean'])} "
        f"instructions on the M4F and {n(fw3['tick_mean'])} on the M3 (worst {n(fw4['tick_worst'])} and "
        f"{n(fw3['tick_worst'])}, when a window's search starts); "
        + ("the emulator's 1 GHz of instructions carries that without an overrun"
           if fw4["overruns"] == 0 and fw3["overruns"] == 0 else "the emulator reports overruns")
        + f"; on real parts (a 1 ms tick is 168 000 cycles on a 168 MHz M4F, 72 000 on a 72 MHz M3) "
        + fits(fw4, 168000, "M4F") + "; " + fits(fw3, 72000, "M3")
        + f". The firmware does {steps_a_tick4:.1f} model steps a tick on average, so about "
        f"{n(round(fw4['tick_mean'] / steps_a_tick4, -3)) if steps_a_tick4 else '?'} instructions a step on the M4F "
        f"and {n(round(fw3['tick_mean'] / steps_a_tick4, -3)) if steps_a_tick4 else '?'} on the M3.")
    return s


# The ECU budget (docs/ecu.md, issue 11): docs/figures/ecu.json is build/bench/ecu.json of
# `./scripts/bench ecu --write-docs`; its steps and RAM are checked against the images' run.
CLOCK_MHZ = {"cortex-m4f": 168, "cortex-m3": 72}
BUDGET_GOALS = {  # issue 11's goals: reported, never tuned for
    "cortex-m4f": {"step": 1500, "map": (5000, 10000), "search": (34000, 100000), "kmh": 90},
    "cortex-m3": {"step": 4000, "map": (10000, 20000), "search": (36000, 72000), "kmh": 50},
}
# The step before issue 11's cheap steps (core_bench on d89ee9f): history, not a run of this tree.
STEPS_BEFORE = {"cortex-m4f": {"flat": 1557, "route": 12612}, "cortex-m3": {"flat": 7645, "route": 22180}}


def budget_sections(m4, m3, ecu):
    s = {}
    parts = (("cortex-m4f", m4), ("cortex-m3", m3))

    def share(instr, cpu):
        percent = 100 * instr / (CLOCK_MHZ[cpu] * 1000)
        return f"{percent:.0f} %" if percent >= 10 else f"{percent:.1f} %"

    def listed(items):
        return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]

    rows = []

    def row(label, per_part):
        r = [label]
        for cpu, _ in parts:
            r += per_part(cpu)
        rows.append(r)

    def step_text(cpu):
        i = ecu[cpu]["step_instructions"]
        return [f"{n(i['flat'])} / {n(i['route'])}", f"≤ {n(BUDGET_GOALS[cpu]['step'])}"]

    def graded_text(cpu):
        return [n(ecu[cpu]["step_instructions"]["route_graded"]), f"≤ {n(BUDGET_GOALS[cpu]['step'])}"]

    def tick_text(kind):
        def f(cpu):
            t = ecu[cpu]["tick_instructions"][kind]
            g = BUDGET_GOALS[cpu][kind]
            return [f"{n(t['mean'])} / {n(t['worst'])} ({share(t['mean'], cpu)} / {share(t['worst'], cpu)} of "
                    f"{CLOCK_MHZ[cpu]} MHz)", f"≤ {n(g[0])} / {n(g[1])}"]
        return f

    row("model step, flat / route (`step_instructions`)", step_text)
    row("model step, the route on a 2 % grade (`step_instructions.route_graded`)", graded_text)
    row("tick with the map, mean / worst (`tick_instructions.map`)", tick_text("map"))
    row("tick searching, mean / worst (`tick_instructions.search`)", tick_text("search"))
    row("sustained speed of the on-board search (`search_sustained_kmh`)",
        lambda cpu: [f"{ecu[cpu]['search_sustained_kmh']:g} km/h", f"≥ {BUDGET_GOALS[cpu]['kmh']}"])
    row("code in flash, route and map excluded (`flash_code_bytes`)",
        lambda cpu: [kib(ecu[cpu]["flash_code_bytes"]), "≤ 64 KiB"])
    row("the monitor's RAM (`ram_bytes`)", lambda cpu: [f"{n(ecu[cpu]['ram_bytes'])} B", "≤ 8 KiB"])
    s["ecu-budget"] = table(["figure (`ecu.json` key)", "Cortex-M4F, float", "goal", "Cortex-M3, fixed", "goal"],
                            rows)

    def verdict(cpu, name):
        e, g = ecu[cpu], BUDGET_GOALS[cpu]
        i, tm, ts = e["step_instructions"], e["tick_instructions"]["map"], e["tick_instructions"]["search"]
        checks = [("the step", max(i["flat"], i["route"], i["route_graded"]) <= g["step"]),
                  ("the tick with a map", tm["mean"] <= g["map"][0] and tm["worst"] <= g["map"][1]),
                  ("the tick searching", ts["mean"] <= g["search"][0] and ts["worst"] <= g["search"][1]),
                  ("the sustained speed", e["search_sustained_kmh"] >= g["kmh"]),
                  ("flash", e["flash_code_bytes"] <= 64 * 1024), ("RAM", e["ram_bytes"] <= 8192)]
        met = [c for c, ok in checks if ok]
        missed = [c for c, ok in checks if not ok]
        if not missed:
            return f"the {name} meets every goal"
        if not met:
            return f"the {name} meets none"
        return f"the {name} meets those for {listed(met)} and misses those for {listed(missed)}"
    m4t, m3t = ecu["cortex-m4f"]["tick_instructions"], ecu["cortex-m3"]["tick_instructions"]
    s["ecu-budget-verdict"] = (
        f"With a map on board a tick takes on average {share(m4t['map']['mean'], 'cortex-m4f')} of the M4F's "
        f"millisecond and {share(m3t['map']['mean'], 'cortex-m3')} of the M3's; searching on board, "
        f"{share(m4t['search']['mean'], 'cortex-m4f')} and {share(m3t['search']['mean'], 'cortex-m3')}. Against "
        f"issue 11's goals {verdict('cortex-m4f', 'M4F')}; {verdict('cortex-m3', 'M3')}.")

    srows = []
    for label, key, before in (("flat road", "flat", True), ("route in flash", "route", True),
                               ("the route on a 2 % grade", "route_graded", False)):
        if before:
            srows.append((f"{label}, before (`core_bench` on d89ee9f)", n(STEPS_BEFORE["cortex-m4f"][key]),
                          n(STEPS_BEFORE["cortex-m3"][key])))
        srows.append((f"{label}, now", n(ecu["cortex-m4f"]["step_instructions"][key]),
                      n(ecu["cortex-m3"]["step_instructions"][key])))
    m4e, m3e = ecu["cortex-m4f"], ecu["cortex-m3"]
    s["monitor-budget"] = (
        f"with a map, {n(m4t['map']['mean'])} instructions a tick on the M4F ({share(m4t['map']['mean'], 'cortex-m4f')} "
        f"of 168 MHz) and {n(m3t['map']['mean'])} on the M3 ({share(m3t['map']['mean'], 'cortex-m3')} of 72 MHz); "
        f"searching on board with the speed band at {m4e['budget_steps_per_tick']} and {m3e['budget_steps_per_tick']} "
        f"steps a tick, {n(m4t['search']['mean'])} on the M4F ({share(m4t['search']['mean'], 'cortex-m4f')}) and "
        f"{n(m3t['search']['mean'])} on the M3 ({share(m3t['search']['mean'], 'cortex-m3')}), the look-ahead keeping "
        f"up with every cruise up to {m4e['search_sustained_kmh']:g} km/h on the M4F and "
        f"{m3e['search_sustained_kmh']:g} km/h on the M3.")
    s["ecu-route-steps"] = table(["step", "Cortex-M4F, float (goal ≤ 1 500)", "Cortex-M3, fixed (goal ≤ 4 000)"],
                                 srows)
    return s


def budget_consistent(preset, fresh):
    """docs/figures/ecu.json (./scripts/bench ecu --write-docs) against this run of the images:
    the step and the monitor's RAM are measured by both, so a stale budget table fails here."""
    ecu = load("ecu").get(preset)
    if ecu is None:
        return [f"docs/figures/ecu.json has no {preset}"]
    out = []
    for key, have in (("flat", fresh["step_instructions"]["flat_nonlinear"]),
                      ("route", fresh["step_instructions"]["route"]),
                      ("route_graded", fresh["step_instructions"]["route_graded"])):
        if ecu["step_instructions"][key] != have:
            out.append(f"step_instructions.{key}: ecu.json {ecu['step_instructions'][key]}, this run {have}")
    if ecu["ram_bytes"] != fresh["firmware"]["monitor_ram_b"]:
        out.append(f"ram_bytes: ecu.json {ecu['ram_bytes']}, this run {fresh['firmware']['monitor_ram_b']}")
    return out


def fits(fw, cycles, cpu):
    if fw["tick_worst"] <= cycles:
        return f"the {cpu}'s worst tick fits"
    if fw["tick_mean"] <= cycles:
        return f"the {cpu}'s mean tick fits, its worst does not"
    return f"the {cpu}'s does not (its mean is {fw['tick_mean'] / cycles:.1f} ticks' worth)"


def goals(m4, m3):
    names = {"flat_linear": "linear (flat road)", "flat_small_angle": "small angle (flat road)", "flat_nonlinear":
             "non-linear (flat road)", "hump": "hump", "profile": "recorded profile"}

    def step_goal(f, bar):
        i = f["step_instructions"]
        met = [names[k] for k in names if i[k] <= bar]
        not_met = [names[k] for k in names if i[k] > bar]
        figures = "; ".join(f"{names[k]} {n(i[k])}" for k in names)
        verdict = ("met on every road" if not not_met else
                   "not met" if not met else f"met by {', '.join(met)}; not by {', '.join(not_met)}")
        return figures, verdict
    images = [(name, cpu, f["images"][name]["flash_b"]) for name in IMAGES for cpu, f in (("M4F", m4), ("M3", m3))]
    largest = max(images, key=lambda x: x[2])
    over = [f"`{a}` {c}" for a, c, b in images if b > 64 * 1024]
    r4, r3 = m4["firmware"]["monitor_ram_b"], m3["firmware"]["monitor_ram_b"]
    g4, g3 = step_goal(m4, 1500), step_goal(m3, 4000)
    return table(["goal (reported, not tuned for)", "figures", "verdict"], [
        ("M4F float, at most 1 500 instructions per 1 ms model step", g4[0], g4[1]),
        ("M3 fixed, at most 4 000 instructions per model step", g3[0], g3[1]),
        ("flash at most 64 KiB per image", f"the largest: `{largest[0]}` {largest[1]}, {kib(largest[2])}",
         "met by every image" if not over else "not met by " + ", ".join(over)),
        ("RAM at most 8 KiB for the monitor with a 1 s window at 100 Hz, all state included",
         f"{n(r4)} B (M4F, float), {n(r3)} B (M3, fixed)",
         "met" if max(r4, r3) <= 8192 else "not met"),
    ])


MARK = re.compile(r"^(?P<indent>[ \t]*)<!-- generated: (?P<name>[a-z0-9-]+) [^\n]*-->\n(?P<body>.*?)"
                  r"^(?P=indent)<!-- end generated: (?P=name) -->$", re.M | re.S)
PAGES = ["docs/performance.md", "docs/ecu.md", "docs/monitor.md"]


def body_of(text, indent):
    """A section's text as the page holds it: tables as they are, prose wrapped at
    100 columns, every line after the marker's indentation."""
    if text.startswith("|"):
        lines = text.splitlines()
    else:
        # Never between the digit groups of a number (5 224).
        kept = re.sub(r"(?<=\d) (?=\d{3}(?!\d))", "\x00", text)
        kept = re.sub(r"(?<=\d) (?=(GHz|MHz|KiB|km/h|ppm|dB|µs|ms|B|k|M|s|m)\b)", "\x00", kept)
        lines = [line.replace("\x00", " ") for line in
                 textwrap.wrap(kept, width=100 - len(indent), break_long_words=False, break_on_hyphens=False)]
    return "".join(indent + line + "\n" for line in lines)


def render(check=False):
    s = sections()
    used, stale = set(), []
    for page in PAGES:
        path = ROOT / page
        text = path.read_text()

        def replace(m):
            name, indent = m.group("name"), m.group("indent")
            if name not in s:
                raise FigureError(f"{page}: unknown generated section '{name}'")
            used.add(name)
            body = body_of(s[name], indent)
            if m.group("body") != body:
                stale.append(f"{page}: section '{name}'")
            head = m.group(0)[: m.start("body") - m.start(0)]
            return head + body + f"{indent}<!-- end generated: {name} -->"
        new = MARK.sub(replace, text)
        if not check and new != text:
            path.write_text(new)
    missing = sorted(set(s) - used)
    if missing:
        raise FigureError("sections no page has markers for: " + ", ".join(missing))
    return stale


# ---------------------------------------------------------------- checks


def differences(old, new, path=""):
    out = []
    if isinstance(old, dict) and isinstance(new, dict):
        for k in sorted(set(old) | set(new)):
            if k not in old or k not in new:
                out.append(f"{path}{k}: {'missing from the committed figures' if k not in old else 'no longer measured'}")
            else:
                out += differences(old[k], new[k], f"{path}{k}.")
    elif isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        for i, (a, b) in enumerate(zip(old, new)):
            out += differences(a, b, f"{path}{i}.")
    elif old != new:
        out.append(f"{path.rstrip('.')}: committed {old!r}, measured {new!r}")
    return out


def compare(name, fresh, regenerate=REGENERATE):
    committed = load(name)
    diff = differences(committed, fresh)
    if diff:
        print(f"docs/figures/{name}.json is not what a run gives (regenerate the figures with {regenerate}):")
        for d in diff:
            print("  " + d)
        return 1
    print(f"docs/figures/{name}.json: every figure is what a run gives")
    return 0


def check_paper(tool):
    """docs/paper.md is what `halftruck paper` writes (its figures aside: PNG bytes are gnuplot's)."""
    with tempfile.TemporaryDirectory(prefix="halftruck-paper-") as tmp:
        subprocess.run([str(Path(tool).resolve()), "paper", "--no-plots", "--out-dir", tmp], check=True,
                       capture_output=True, cwd=tmp)
        fresh = Path(tmp, "paper.md").read_text()
    committed = (ROOT / "docs" / "paper.md").read_text()
    committed = committed[: committed.find("\n## Figures\n") + 1] if "\n## Figures\n" in committed else committed
    if fresh != committed:
        print("docs/paper.md is not what `halftruck paper` writes: regenerate it with build/host/bin/halftruck paper")
        return 1
    print("docs/paper.md is what `halftruck paper` writes")
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["ecu", "host", "bench", "ecu-bench", "render", "check-ecu", "check-host"])
    p.add_argument("--build")
    p.add_argument("--board")
    p.add_argument("--cpu", help="cortex-m4f or cortex-m3 (default: the build folder's name)")
    p.add_argument("--logs")
    p.add_argument("--tool")
    p.add_argument("--core-tests")
    p.add_argument("--json", help="ecu-bench: build/bench/ecu.json of ./scripts/bench ecu")
    p.add_argument("--write", action="store_true")
    a = p.parse_args()
    try:
        if a.what in ("ecu", "check-ecu"):
            preset = a.cpu or Path(a.build).name
            if preset not in PRESETS:
                raise FigureError(f"--cpu {preset}: expected one of {', '.join(PRESETS)}")
            fresh = ecu_figures(a.build, a.board, a.logs)
            golden = (ROOT / "tests" / "target" / "golden_vectors.hpp").read_text()
            which = "kGoldenMonitorFloat" if PRESETS[preset][2] == "float" else "kGoldenMonitorFixed"
            fresh["golden_steps"] = int(re.search(which + r" = \{.*?\n\s+(\d+)u, \d+u, \d+u, \d+u(?:, \d+u)*\};", golden,
                                                  re.S).group(1))
            if a.what == "check-ecu":
                stale = budget_consistent(preset, fresh)
                for d in stale:
                    print(f"docs/figures/ecu.json is not what this build measures (regenerate it with "
                          f"./scripts/bench ecu --write-docs): {d}")
                return compare(preset, fresh) or (1 if stale else 0)
            if a.write:
                (FIGURES / f"{preset}.json").write_text(json.dumps(fresh, indent=1) + "\n")
            else:
                print(json.dumps(fresh, indent=1))
        elif a.what in ("host", "check-host"):
            fresh = host_figures(a.tool, a.core_tests)
            if a.what == "check-host":
                failed = compare("host", fresh) + check_paper(a.tool)
                stale = render(check=True)
                for s in stale:
                    print(f"{s} is not what docs/figures/*.json render (edited by hand? run "
                          f"python3 scripts/lib/doc_figures.py render)")
                if not stale:
                    print("every generated section of " + ", ".join(PAGES) + " is what the figures render")
                return 1 if failed or stale else 0
            if a.write:
                (FIGURES / "host.json").write_text(json.dumps(fresh, indent=1) + "\n")
            else:
                print(json.dumps(fresh, indent=1))
        elif a.what == "ecu-bench":
            fresh = json.loads(Path(a.json).read_text())
            if a.write:
                (FIGURES / "ecu.json").write_text(json.dumps(fresh, indent=1, sort_keys=True) + "\n")
                render()
            else:
                compare("ecu", fresh, "./scripts/bench ecu --write-docs")
        elif a.what == "bench":
            (FIGURES / "bench.json").write_text(json.dumps(bench_figures(a.build), indent=1) + "\n")
        elif a.what == "render":
            render()
    except FigureError as e:
        print(f"doc_figures: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
