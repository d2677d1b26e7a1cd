#!/usr/bin/env python3
"""The highest cruise speed at which the on-board look-ahead keeps up on a route.

usage: sustained_speed.py HALFTRUCK ROUTE --scalar S --budget-steps N [--refine-steps N] [--run-start-steps N]
                          [--search-dt S] [--metric rcl|iso2631] [--truck T] [--json OUT.json]

The drive is the ECU benchmark's (tests/target/monitor_bench.cpp): 10 s standing,
1.5 m/s^2 up to the cruise speed, held to the route's end. It keeps up at a speed
when `halftruck replay` reports the limit ahead never not ready while the truck
moves (seconds_limit_not_ready_moving == 0). The look-ahead's answers depend on
model steps, not on time, so the host with the ECU's scalar and budget gives the
ECU's figure. Speeds are tried up from 5 km/h in 5 km/h steps while they keep
up, then in 1 km/h steps above the last that did; the figure is the highest
speed reached so, every one below it having kept up too (a speed that happens
to keep up above one that does not is not the figure).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

STAND_S, ACCEL_MPS2 = 10.0, 1.5


def drive_csv(path, cruise_kmh, length_m):
    v_top = cruise_kmh / 3.6
    with open(path, "w") as f:
        f.write("time_s,speed_kmh\n")
        t, x, dt = 0.0, 0.0, 0.01
        while x < length_m:
            v = 0.0 if t < STAND_S else min(v_top, ACCEL_MPS2 * (t - STAND_S))
            f.write(f"{t:.2f},{3.6 * v:.4f}\n")
            x += v * dt
            t += dt


def keeps_up(args, route_length_m, cruise_kmh, tmp):
    path = os.path.join(tmp, f"drive_{cruise_kmh}.csv")
    drive_csv(path, cruise_kmh, route_length_m - 10.0)
    cmd = [args.halftruck, "replay", "--road-file", args.route, "--drive", path, "--truck", args.truck,
           "--scalar", args.scalar, "--budget-steps", str(args.budget_steps), "--json"]
    if args.refine_steps is not None:
        cmd += ["--refine-steps", str(args.refine_steps)]
    if args.run_start_steps:
        cmd += ["--run-start-steps", str(args.run_start_steps)]
    if args.search_dt is not None:
        cmd += ["--search-dt", repr(args.search_dt)]
    if args.metric:
        cmd += ["--metric", args.metric]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["seconds_limit_not_ready_moving"] == 0


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("halftruck")
    p.add_argument("route")
    p.add_argument("--scalar", default="double")
    p.add_argument("--budget-steps", type=int, required=True)
    p.add_argument("--refine-steps", type=int)
    p.add_argument("--run-start-steps", type=int, default=0)
    p.add_argument("--search-dt", type=float, help="the search's step, s (default: the twin's 1 ms)")
    p.add_argument("--metric", choices=["rcl", "iso2631"], help="what comfort is judged by (default rcl)")
    p.add_argument("--truck", default="damped")
    p.add_argument("--json")
    p.add_argument("--figure", action="store_true", help="also print 'figure search_sustained_kmh N'")
    args = p.parse_args()
    info = subprocess.run([args.halftruck, "road", "info", args.route, "--json"], check=True,
                          capture_output=True, text=True).stdout
    length_m = json.loads(info)["length_m"]
    with tempfile.TemporaryDirectory() as tmp:
        results = {}

        def test(v):
            if v not in results:
                results[v] = keeps_up(args, length_m, v, tmp)
            return results[v]

        # Up from 5 km/h in 5 km/h steps while it keeps up, then 1 km/h steps above the last.
        best = 0
        for v in range(5, 126, 5):
            if not test(v):
                break
            best = v
        for v in range(best + 1, min(best + 5, 126)):
            if not test(v):
                break
            best = v
    figure = {"search_sustained_kmh": best, "scalar": args.scalar, "budget_steps_per_tick": args.budget_steps,
              "tried": {str(k): v for k, v in sorted(results.items())}}
    print(f"sustained speed of the on-board search ({args.scalar}, {args.budget_steps} steps a tick): {best} km/h")
    if args.figure:
        print(f"figure search_sustained_kmh {best}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(figure, f, indent=2)
            f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
