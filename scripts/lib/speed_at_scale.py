#!/usr/bin/python3
"""The whole-process figures of issue 13, printed and written as JSON (./scripts/bench):

* `halftruck limit` on the 200 m ISO 8608 class A road and the gentle hump: the core's search one
  speed at a time (--scalar-search: what main ran before the lanes) against the search in lanes on
  every core, the best of five runs each (wall time of the whole process);
* `halftruck map` of the bundled 2.6 km route, the best of two;
* scripts/map-cluster on a LocalCluster of 2 workers over a fleet of copies of the bundled route:
  routes and model steps per second per worker, and the arithmetic of the issue's road network.

    scripts/lib/speed_at_scale.py HALFTRUCK --json OUT.json [--routes N]
"""

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def timed(command, runs):
    """The best wall and CPU time (user + system) of `runs` runs, and the last run's output."""
    best_wall = best_cpu = float("inf")
    out = ""
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        started = time.monotonic()
        run = subprocess.run(command, cwd=REPO, capture_output=True, text=True, check=True)
        wall = time.monotonic() - started
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        best_wall, best_cpu, out = min(best_wall, wall), min(best_cpu, cpu), run.stdout
    return best_wall, best_cpu, out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("halftruck")
    parser.add_argument("--json", required=True)
    parser.add_argument("--routes", type=int, default=6)
    args = parser.parse_args()
    halftruck = os.path.abspath(args.halftruck)
    work = os.path.join(os.path.dirname(os.path.abspath(args.json)), "speed_at_scale")
    os.makedirs(work, exist_ok=True)
    road = os.path.join(work, "iso_a_200m.csv")
    subprocess.run([halftruck, "road", "iso8608", "--class", "A", "--length-m", "200", "--seed", "1",
                    "--out", road], check=True, capture_output=True)
    figures = {"cores": os.cpu_count(), "load_average": os.getloadavg()[0], "limit": {}}

    for name, road_args in (("iso8608_class_a_200m", ["--road-file", road]),
                            ("gentle_hump", ["--road", "half-sine:height=0.06,length=10"])):
        command = [halftruck, "limit", "--truck", "damped", *road_args, "--json"]
        core_wall, core_cpu, core_out = timed(command + ["--scalar-search"], 5)
        lanes_wall, lanes_cpu, lanes_out = timed(command, 5)
        core, lanes = json.loads(core_out), json.loads(lanes_out)
        assert core["limit_kmh"] == lanes["limit_kmh"] and core["steps"] == lanes["steps"], (core, lanes)
        figures["limit"][name] = {
            "limit_kmh": lanes["limit_kmh"], "steps": lanes["steps"], "lane_steps": lanes["lane_steps"],
            "settled_steps": lanes["settled_steps"],
            "threads": lanes["threads"], "core_search_wall_s": core_wall, "core_search_cpu_s": core_cpu,
            "lanes_wall_s": lanes_wall, "lanes_cpu_s": lanes_cpu, "speed_up": core_wall / lanes_wall}
        print(f"limit, {name}: {lanes['limit_kmh']} km/h; whole process {core_wall * 1e3:.0f} ms one speed at "
              f"a time (--scalar-search), {lanes_wall * 1e3:.0f} ms in lanes on {lanes['threads']} threads: "
              f"{core_wall / lanes_wall:.1f}x ({lanes['lane_steps']} lane steps for the search's {lanes['steps']}, "
              f"{lanes['settled_steps']} of them not run: settled)")

    route = os.path.join(REPO, "data/routes/demo_route.csv")
    map_wall, map_cpu, map_out = timed([halftruck, "map", "--route-file", route, "--truck", "damped", "--json"], 2)
    steps = json.loads(map_out)["steps"]
    figures["map"] = {"wall_s": map_wall, "cpu_s": map_cpu, "steps": steps}
    print(f"map of the bundled route: {map_wall:.2f} s wall, {map_cpu:.2f} s CPU, {steps} model steps "
          f"({steps / map_cpu / 1e6:.1f} M steps per CPU second)")

    # The fleet: copies of the bundled route (each its own stem), on 2 local workers.
    fleet = os.path.join(work, "fleet")
    shutil.rmtree(fleet, ignore_errors=True)
    os.makedirs(os.path.join(fleet, "routes"))
    with open(os.path.join(fleet, "fleet.csv"), "w") as f:
        f.write("route,params\n")
        for i in range(args.routes):
            shutil.copy(route, os.path.join(fleet, "routes", f"route_{i + 1}.csv"))
            f.write(f"routes/route_{i + 1}.csv,\n")
    workers = 2
    out = os.path.join(fleet, "out")
    started = time.monotonic()
    subprocess.run([os.path.join(REPO, "scripts/map-cluster"), "--halftruck", halftruck, "--manifest",
                    os.path.join(fleet, "fleet.csv"), "--out", out, "--truck", "damped",
                    "--local-workers", str(workers)], cwd=REPO, check=True, capture_output=True)
    wall = time.monotonic() - started
    total_steps = sum(json.load(open(os.path.join(out, f"route_{i + 1}.json")))["steps"] for i in range(args.routes))
    per_worker_routes = args.routes / wall / workers
    per_worker_steps = total_steps / wall / workers
    km = args.routes * 2.6307
    figures["cluster"] = {"workers": workers, "routes": args.routes, "wall_s": wall, "steps": total_steps,
                          "routes_per_s_per_worker": per_worker_routes,
                          "steps_per_s_per_worker": per_worker_steps, "km_per_h_per_worker": km / wall / workers * 3600}
    print(f"map-cluster, {args.routes} copies of the bundled route on {workers} local workers: {wall:.1f} s "
          f"wall (cluster start-up included), {per_worker_routes:.3f} routes and {per_worker_steps / 1e6:.2f} M "
          f"model steps per second per worker, {km / wall / workers * 3600:.0f} km of route per hour per worker")

    # The network: 100 000 km, windows every 30 m, 5 payloads, 10 truck types.
    maps = 5 * 10
    network_steps = 100000.0 / 2.6307 * steps * maps  # at the bundled route's steps per km
    core_hours = network_steps / per_worker_steps / 3600
    figures["network"] = {"km": 100000, "maps": maps, "steps_at_bundled_route_density": network_steps,
                          "worker_hours": core_hours, "issue_steps": 1e12,
                          "worker_hours_issue_steps": 1e12 / per_worker_steps / 3600}
    print(f"the issue's network (100 000 km x 5 payloads x 10 trucks) at the bundled route's "
          f"{steps / 2.6307 / 1e6:.1f} M steps per km: {network_steps:.2e} model steps, {core_hours:.0f} "
          f"worker-hours ({core_hours / 100:.0f} h on 100 cores); the issue's 1e12 steps: "
          f"{1e12 / per_worker_steps / 3600:.0f} worker-hours")
    with open(args.json, "w") as f:
        json.dump(figures, f, indent=2)
        f.write("\n")
    print(f"wrote {args.json}")


if __name__ == "__main__":
    sys.exit(main())
