#!/usr/bin/python3
"""Writes a synthetic benchmark campaign as OMPL logs, for bench/serve_bench.sh.

    bench/make_campaign_logs.py OUT_DIR [--runs 5000] [--planners 10] [--seed 1]

20 experiments (5 problems x 2 versions x 2 values of the experiment parameter
`density`, plus the INTEGER parameter `dof`), PLANNERS planner configurations
each with its own `range` parameter, RUNS runs per planner and experiment
(20 x 10 x 5000 = 1,000,000 runs by default), 3 progress samples per run,
the status enum, booleans, and `simplified` twins so that every plot of
`benchlog serve` has data. Prints the number of logs, runs and bytes written.
The values are random (seeded), in the ranges real logs have.
"""
import argparse
import os
import random

STATUS = ("status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
          "Approximate solution|Exact solution|Crash|Unknown status|Unknown status")
PLANNERS = ["RRT", "RRTConnect", "RRTstar", "PRM", "PRMstar", "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "SBL",
            "BITstar", "FMT", "LazyPRM", "STRIDE", "PDST", "ProjEST"]
PROBLEMS = ["kitchen", "bookshelf", "maze", "cubicles", "twistycool"]
VERSIONS = ["1.5.2", "1.6.0"]
DENSITIES = ["0.25", "0.5"]
RUN_PROPERTIES = ["best cost REAL", "iterations INTEGER", "simplified solution length REAL", "solution length REAL",
                  "solved BOOLEAN", "status ENUM", "time REAL"]


def write_log(path, rng, problem, version, density, dof, planners, runs, limit):
    with open(path, "w", buffering=1 << 20) as out:
        w = out.write
        w(f"OMPL version {version}\nExperiment {problem}\n2 experiment properties\n"
          f"density REAL = {density}\ndof INTEGER = {dof}\n"
          f"Running on bench-{problem}\nStarting at 2026-12-01 10:00:00\n<<<|\nsynthetic setup\n|>>>\n"
          f"<<<|\nArchitecture: x86_64\n|>>>\n{rng.randrange(1 << 40)} is the random seed\n"
          f"{limit} seconds per run\n4096 MB per run\n{runs} runs per planner\n"
          f"{runs * len(planners) * 0.5:.1f} seconds spent to collect the data\n1 enum type\n{STATUS}\n"
          f"{len(planners)} planners\n")
        for index, name in enumerate(planners):
            w(f"geometric_{name}\n1 common properties\nrange = {index * 0.5:g}\n")
            w(f"{len(RUN_PROPERTIES)} properties for each run\n" + "".join(p + "\n" for p in RUN_PROPERTIES))
            w(f"{runs} runs\n")
            speed = 0.3 + 0.15 * index + (0.1 if version == VERSIONS[1] else 0.0)
            samples = []
            rows = []
            for _ in range(runs):
                t = min(limit, rng.lognormvariate(-1.0 + speed, 0.6))
                solved = t < limit
                length = rng.uniform(10, 30)
                cost = length * rng.uniform(1.0, 1.2)
                iterations = int(t * 4000)
                rows.append(f"{cost:.6g}; {iterations}; {length * 0.8:.6g}; {length:.6g}; {int(solved)}; "
                            f"{6 if solved else 4}; {t:.6g}; \n")
                samples.append(";".join(f"{cost * (1.6 - 0.3 * k):.6g},{iterations * (k + 1) // 3},{t * (k + 1) / 3:.6g},"
                                        for k in range(3)) + ";\n")
            w("".join(rows))
            w("3 progress properties for each run\nbest cost REAL\niterations INTEGER\ntime REAL\n")
            w(f"{runs} runs\n")
            w("".join(samples))
            w(".\n")
    return os.path.getsize(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("--runs", type=int, default=5000, help="runs per planner and experiment")
    parser.add_argument("--planners", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1)
    a = parser.parse_args()
    if not 1 <= a.planners <= len(PLANNERS) or a.runs < 1:
        parser.error(f"--planners must be 1..{len(PLANNERS)} and --runs positive")
    os.makedirs(a.out, exist_ok=True)
    rng = random.Random(a.seed)
    logs = size = 0
    for problem in PROBLEMS:
        for version in VERSIONS:
            for density in DENSITIES:
                path = os.path.join(a.out, f"{problem}-{version}-{density}.log")
                size += write_log(path, rng, problem, version, density, 6 + PROBLEMS.index(problem), PLANNERS[:a.planners], a.runs, 10)
                logs += 1
    print(f"{logs} logs, {logs * a.planners * a.runs} runs, {size} bytes in {a.out}")


if __name__ == "__main__":
    main()
