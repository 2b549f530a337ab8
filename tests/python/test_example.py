"""examples/python: the pure-Python RRT's log passes `benchlog conform --strict`, merges
with an OMPL log of benchlog-produce, and the plot script draws the database."""

import json
import os
import subprocess
import sys

import pytest

from conftest import PRODUCE, SOURCE_DIR, cli, tables

EXAMPLE = SOURCE_DIR / "examples" / "python"


def run(*args, cwd):
    r = subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, cwd=cwd, env=os.environ)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_the_example_benchmarks_merges_and_plots(tmp):
    if not PRODUCE:
        pytest.skip("benchlog-produce is not built (no OMPL)")
    ompl = tmp / "ompl.log"
    subprocess.run([PRODUCE, "-p", "RRTConnect", "-p", "RRT", "-t", "0.2", "-n", "3", "-s", "7", "-o", ompl], check=True, capture_output=True)
    log = tmp / "rrt.log"
    database = tmp / "results.db"
    out = run(EXAMPLE / "rrt_benchmark.py", "-o", log, "-n", "3", "-t", "0.3", "--merge", database, ompl, cwd=tmp)
    assert "2 logs merged" in out
    report = json.loads(cli("conform", "--strict", "--format", "json", log).stdout)
    assert report["pass"] and report["files"][0]["warnings"] == 0
    experiments = [row[1] for row in tables(database)["experiments"][1]]
    assert experiments == ["discs2d", "maze"]
    png = tmp / "solve_times.png"
    out = run(EXAMPLE / "plot_solve_times.py", database, png, cwd=tmp)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "pyrrt_RRT_0.1_0.2" in out and "geometric_RRTConnect" in out
