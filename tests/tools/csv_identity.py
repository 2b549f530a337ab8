"""Experiment identity in CSV and JSON Lines (spec/csv.md, "Tables and columns"):
the public corpus merged into one database and exported, every row of runs.csv,
progress.csv and planners.csv joins to exactly one experiments.csv row, every
progress row to exactly one run, and the JSON Lines of each log name their runs
the same way. Usage: csv_identity.py BENCHLOG CORPUS_DIR WORK_DIR"""
import collections
import csv
import glob
import json
import os
import sqlite3
import subprocess
import sys

csv.field_size_limit(1 << 30)
benchlog, corpus, work = sys.argv[1:4]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(*args):
    p = subprocess.run([benchlog, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"benchlog {' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p


def rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


logs = sorted(glob.glob(os.path.join(corpus, "*.log")))
db = os.path.join(work, "corpus.db")
if os.path.exists(db):
    os.remove(db)
run("merge", "-q", "-d", db, *logs)
out = os.path.join(work, "csv")
run("export", db, "--to", "csv", "-o", out)

experiments = rows(os.path.join(out, "experiments.csv"))
ids = collections.Counter(e["id"] for e in experiments)
names = {e["name"] for e in experiments}
con = sqlite3.connect(db)
db_ids = sorted(str(i) for (i,) in con.execute("SELECT id FROM experiments"))
check(sorted(ids) == db_ids, f"experiments.csv ids {sorted(ids)} are not the database's {db_ids}")
check(all(n == 1 for n in ids.values()), "an experiments.csv id repeats")
print(f"{len(logs)} logs: {len(experiments)} experiments under {len(names)} names")

runs = rows(os.path.join(out, "runs.csv"))
run_keys = collections.Counter((r["experimentid"], r["planner"], r["run"]) for r in runs)
check(all(n == 1 for n in run_keys.values()), "(experimentid, planner, run) names two runs")
check(all(r["experimentid"] in ids for r in runs), "a runs.csv row joins to no experiment")
per_experiment = collections.Counter(r["experimentid"] for r in runs)
db_runs = {str(e): n for e, n in con.execute("SELECT experimentid, count(*) FROM runs GROUP BY experimentid")}
check(dict(per_experiment) == db_runs, "runs per experimentid differ from the database's runs per experiments.id")

progress = rows(os.path.join(out, "progress.csv"))
check(all((p["experimentid"], p["planner"], p["run"]) in run_keys for p in progress), "a progress.csv row joins to no run")
check(all(p["experimentid"] in ids for p in progress), "a progress.csv row joins to no experiment")
db_progress = con.execute("SELECT count(*) FROM progress").fetchone()[0]
check(len(progress) == db_progress, f"{len(progress)} progress rows, the database has {db_progress}")

planners = rows(os.path.join(out, "planners.csv"))
planner_keys = collections.Counter((p["experimentid"], p["planner"]) for p in planners)
check(all(n == 1 for n in planner_keys.values()), "(experimentid, planner) names two planner blocks")
check(all((r["experimentid"], r["planner"]) in planner_keys for r in runs), "a run joins to no planners.csv row")

# The runs of each experiment name the database's: the same planners with as many runs.
db_planner_runs = collections.Counter(
    (str(e), n) for e, n in con.execute("SELECT runs.experimentid, plannerConfigs.name FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid"))
csv_planner_runs = collections.Counter((r["experimentid"], r["planner"]) for r in runs)
check(db_planner_runs == csv_planner_runs, "runs per (experimentid, planner) differ from the database's")
print(f"runs.csv {len(runs)} rows, progress.csv {len(progress)}, planners.csv {len(planners)}: each joins to exactly one experiment")

# JSON Lines of each log: experimentid 1 (one experiment), run indexes 0, 1, ... per planner block,
# as many rows as runs.csv has for that experiment (the merge numbers the logs in argument order).
jsonl_rows = 0
for k, log in enumerate(logs, start=1):
    text = run("convert", log, "--to", "jsonl").stdout
    objects = [json.loads(line) for line in text.splitlines() if line]
    jsonl_rows += len(objects)
    check(all(o["experimentid"] == 1 for o in objects), f"{log}: experimentid is not 1")
    keys = collections.Counter((o["planner"], o["run"]) for o in objects)
    check(all(n == 1 for n in keys.values()), f"{log}: (planner, run) names two runs")
    for planner in {o["planner"] for o in objects}:
        indexes = sorted(o["run"] for o in objects if o["planner"] == planner)
        check(indexes == list(range(len(indexes))), f"{log}: the runs of {planner} are not numbered 0, 1, ...")
    check(len(objects) == per_experiment.get(str(k), 0), f"{log}: {len(objects)} JSON Lines, runs.csv has {per_experiment.get(str(k), 0)} runs of experiment {k}")
print(f"JSON Lines of the {len(logs)} logs: {jsonl_rows} runs, each named by (experimentid, planner, run)")

# A planner whose runs are in two blocks (as an export writes interleaved runs) numbers
# its runs on across the blocks, and planners.csv has it once.
fixture = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "fixtures", "valid", "ompl-1.6-two-planners.log")
lines = open(fixture, encoding="utf-8").read().split("\n")
split = os.path.join(work, "split.log")
with open(split, "w", encoding="utf-8") as f:
    f.write("\n".join(lines[:36] + lines[22:36]) + "\n")
split_runs = list(csv.DictReader(run("convert", split, "--to", "csv").stdout.splitlines()))
check([r["run"] for r in split_runs] == ["0", "1", "2", "3"], f"runs of one planner in two blocks: {[r['run'] for r in split_runs]}")
split_jsonl = [json.loads(line)["run"] for line in run("convert", split, "--to", "jsonl").stdout.splitlines()]
check(split_jsonl == [0, 1, 2, 3], f"JSON Lines runs of one planner in two blocks: {split_jsonl}")
split_planners = list(csv.DictReader(run("convert", split, "--to", "csv", "--table", "planners").stdout.splitlines()))
check(len(split_planners) == 1, f"planners.csv of one planner in two blocks: {len(split_planners)} rows")

for f in failures:
    print("FAIL:", f)
print(f"{1 if failures else 0} failed" if failures else "csv identity: all checks passed")
sys.exit(1 if failures else 0)
