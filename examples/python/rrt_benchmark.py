#!/usr/bin/env python3
"""A planner library that is not OMPL, benchmarked into an OMPL benchmark log from Python.

A pure-Python RRT (no OMPL) plans for a point robot in the unit square among
circular obstacles; each planner configuration runs several times and every run
is recorded with benchlog.LogWriter, under OMPL's property names (time, solved,
status, solution length, graph states, iterations, best cost), so that the log
merges into one database with OMPL's own logs and Planner Arena plots both.

    python3 rrt_benchmark.py -o rrt.log                      # 3 configurations x 5 runs
    benchlog conform --strict rrt.log
    python3 rrt_benchmark.py -o rrt.log --merge results.db ompl.log   # and merge with an OMPL log
"""

import argparse
import math
import platform
import random
import time

import benchlog

# The problem: start bottom left, goal top right, a field of discs between them.
START = (0.05, 0.05)
GOAL = (0.95, 0.95)
GOAL_RADIUS = 0.05
OBSTACLES = [(0.3, 0.3, 0.15), (0.7, 0.25, 0.12), (0.25, 0.75, 0.12), (0.6, 0.65, 0.17), (0.85, 0.5, 0.08)]


def free(p):
    return 0.0 <= p[0] <= 1.0 and 0.0 <= p[1] <= 1.0 and all((p[0] - x) ** 2 + (p[1] - y) ** 2 > r * r for x, y, r in OBSTACLES)


def motion_free(a, b, resolution=0.005):
    steps = max(1, int(math.dist(a, b) / resolution))
    return all(free((a[0] + (b[0] - a[0]) * k / steps, a[1] + (b[1] - a[1]) * k / steps)) for k in range(1, steps + 1))


def rrt(step, goal_bias, time_limit, rng, progress):
    """RRT with a fixed step; returns (solved, path, iterations, states)."""
    nodes, parents = [START], [-1]
    started = time.perf_counter()
    iterations = 0
    next_sample = 0.01
    while (now := time.perf_counter() - started) < time_limit:
        iterations += 1
        if now >= next_sample:
            progress(now, iterations, len(nodes))
            next_sample += 0.01
        target = GOAL if rng.random() < goal_bias else (rng.random(), rng.random())
        nearest = min(range(len(nodes)), key=lambda i: (nodes[i][0] - target[0]) ** 2 + (nodes[i][1] - target[1]) ** 2)
        near = nodes[nearest]
        d = math.dist(near, target)
        new = target if d <= step else (near[0] + (target[0] - near[0]) * step / d, near[1] + (target[1] - near[1]) * step / d)
        if not motion_free(near, new):
            continue
        nodes.append(new)
        parents.append(nearest)
        if math.dist(new, GOAL) <= GOAL_RADIUS:
            path, i = [], len(nodes) - 1
            while i >= 0:
                path.append(nodes[i])
                i = parents[i]
            return True, path[::-1], iterations, len(nodes)
    return False, [], iterations, len(nodes)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-o", "--output", default="rrt.log", help="the log to write")
    parser.add_argument("-n", "--runs", type=int, default=5, help="runs per configuration")
    parser.add_argument("-t", "--time-limit", type=float, default=0.5, help="seconds per run")
    parser.add_argument("-s", "--seed", type=int, default=1, help="random seed")
    parser.add_argument("--merge", nargs="+", metavar=("DATABASE", "LOG"), help="then merge the log and these logs into DATABASE")
    args = parser.parse_args()

    log = benchlog.LogWriter("discs2d")
    log.set_library("pyrrt", "0.1.0").set_seed(args.seed).set_time_limit(args.time_limit).set_memory_limit(1024)
    log.set_property("obstacles", len(OBSTACLES)).set_property("goal radius", GOAL_RADIUS)
    log.set_setup("point robot in [0,1]^2, start (0.05, 0.05), goal (0.95, 0.95) within 0.05\n"
                  + "".join(f"disc at ({x}, {y}) radius {r}\n" for x, y, r in OBSTACLES))
    log.set_cpuinfo(platform.processor() or platform.machine())
    started = time.perf_counter()
    for step, goal_bias in ((0.05, 0.05), (0.1, 0.05), (0.1, 0.2)):
        planner = log.add_planner(f"pyrrt_RRT_{step}_{goal_bias}", {"range": step, "goal_bias": goal_bias})
        planner.declare_progress_property("iterations", benchlog.PropertyType.INTEGER)
        for k in range(args.runs):
            rng = random.Random(args.seed * 1000 + k)
            run = planner.add_run()
            samples = []
            run_started = time.perf_counter()
            solved, path, iterations, states = rrt(step, goal_bias, args.time_limit, rng, lambda t, i, n: samples.append((t, i)))
            run.set({"time": time.perf_counter() - run_started, "solved": solved, "iterations": iterations, "graph states": states})
            run.set_status(benchlog.PlannerStatus.EXACT_SOLUTION if solved else benchlog.PlannerStatus.TIMEOUT)
            if solved:
                length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
                run.set({"solution length": length, "best cost": length})
            for t, i in samples:
                run.add_progress(t, {"iterations": i})
    log.set_total_time(time.perf_counter() - started)
    log.write(args.output)
    print(f"{args.output}: {log.planner_count} planners x {args.runs} runs")
    if args.merge:
        database, *others = args.merge
        summary = benchlog.merge(database, [args.output, *others])
        print(f"{database}: {summary.merged} logs merged ({summary.runs} runs), {summary.skipped} skipped, {summary.rejected} rejected")
        for r in summary.logs:
            for d in r.diagnostics:
                print(d)
        if summary.rejected:
            raise SystemExit(1)


if __name__ == "__main__":
    main()
