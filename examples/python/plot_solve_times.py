#!/usr/bin/env python3
"""The solve-time distribution per planner of a benchmark database, as a PNG.

Loads the database that `benchlog merge` (or benchlog.merge(), or
ompl_benchmark_statistics) builds with pandas and draws one box per planner
configuration (solved runs), grouped by experiment, with matplotlib:

    python3 plot_solve_times.py results.db solve_times.png
"""

import argparse
import sqlite3

import matplotlib

matplotlib.use("Agg")   # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("database")
    parser.add_argument("png")
    args = parser.parse_args()
    with sqlite3.connect(args.database) as db:
        runs = pd.read_sql_query(
            "SELECT e.name AS experiment, p.name AS planner, r.time, r.solved FROM runs r"
            " JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id", db)
    solved = runs[runs["solved"] == 1]
    groups = [(f"{e}\n{p}", g["time"].to_numpy()) for (e, p), g in solved.groupby(["experiment", "planner"], sort=True)]
    if not groups:
        raise SystemExit(f"{args.database}: no solved runs to plot")
    fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(groups)), 4.5))
    ax.boxplot([t for _, t in groups], labels=[name for name, _ in groups], showfliers=True)
    ax.set_yscale("log")
    ax.set_ylabel("solve time (s, solved runs)")
    ax.set_title(f"{args.database}: {len(solved)} of {len(runs)} runs solved")
    ax.tick_params(axis="x", labelsize=7, rotation=30)
    fig.tight_layout()
    fig.savefig(args.png, dpi=100)
    print(f"{args.png}: {len(groups)} planners")
    for name, t in groups:
        print(f"  {name.replace(chr(10), ' / ')}: {len(t)} solved, median {pd.Series(t).median():.4f} s")


if __name__ == "__main__":
    main()
