#!/usr/bin/python3
"""Reader suite (issue 14): every CSV table and the JSON Lines of every fixture
and corpus log and of `benchlog export` of the test databases, loaded with
default options by pandas, polars, DuckDB, R read.csv and readr, and checked
value by value against the database (spec/csv.md, "What readers make of it").

Each reader runs once over the whole batch: one node process (polars, DuckDB),
one R process, pandas in this process.

  suite.py --benchlog EXE --source DIR --shared DIR --work DIR --node DIR --databases DIR
"""
import argparse
import concurrent.futures
import csv
import json
import os
import pickle
import shutil
import sqlite3
import subprocess
import sys
import time

import compare
import expected
import read_pandas

TABLES = ("runs", "progress", "experiments", "planners")


def sh(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


class case:
    def __init__(self, name, source, kind):
        self.name, self.source, self.kind = name, source, kind
        self.dir = None
        self.db = None
        self.skipped = None
        self.files = []  # (path, format, table, form)


def collect(args):
    cases = []
    groups = [("fixture", os.path.join(args.source, "fixtures", "valid")),
              ("public", os.path.join(args.shared, "corpus", "public")),
              ("dialect", os.path.join(args.shared, "corpus", "dialects"))]
    for prefix, folder in groups:
        for f in sorted(os.listdir(folder)):
            if f.endswith(".log"):
                cases.append(case(f"{prefix}-{f[:-4]}", os.path.join(folder, f), "log"))
    for f in sorted(os.listdir(os.path.join(args.source, "fixtures", "db"))):
        if f.endswith(".sql"):
            cases.append(case(f"db-{f[:-4]}", os.path.join(args.source, "fixtures", "db", f), "sql"))
    public_db = os.path.join(args.shared, "corpus", "public-db")
    for f in sorted(os.listdir(public_db)):
        if f.endswith(".db"):
            cases.append(case(f"public-db-{f[:-3]}", os.path.join(public_db, f), "db"))
    return cases


def build_log(args, c):
    exe = args.benchlog
    first = sh([exe, "convert", c.source, "--to", "csv", "-o", os.path.join(c.dir, "runs.csv")])
    if first.returncode == 1:
        c.skipped = "not a valid log (benchlog convert exit 1)"
        return
    if first.returncode != 0:
        raise RuntimeError(f"{c.name}: convert: {first.stderr}")
    c.db = os.path.join(args.databases, c.name + ".sqlite")  # benchlog merge of the log (databases.py)
    if not os.path.exists(c.db):
        raise RuntimeError(f"{c.name}: no database {c.db}")
    for t in TABLES:
        for form, suffix in (("name", ".csv"), ("overflow", ".overflow.csv")):
            out = os.path.join(c.dir, t + suffix)
            if not (t == "runs" and form == "name"):
                r = sh([exe, "convert", c.source, "--to", "csv", "--table", t, "--nonfinite", form, "-o", out])
                if r.returncode != 0:
                    raise RuntimeError(f"{c.name}: convert --table {t}: {r.stderr}")
            c.files.append((out, "csv", t, form))
    for form, suffix in (("null", ".jsonl"), ("overflow", ".overflow.jsonl")):
        out = os.path.join(c.dir, "runs" + suffix)
        r = sh([exe, "convert", c.source, "--to", "jsonl", "--nonfinite", form, "-o", out])
        if r.returncode != 0:
            raise RuntimeError(f"{c.name}: convert --to jsonl: {r.stderr}")
        c.files.append((out, "jsonl", "runs", form))


def build_db(args, c):
    exe = args.benchlog
    if c.kind == "sql":
        c.db = os.path.join(c.dir, "db.sqlite")
        db = sqlite3.connect(c.db)
        with open(c.source, encoding="utf-8") as f:
            db.executescript(f.read())
        db.commit()
        db.close()
    else:
        c.db = c.source
    for form, sub in (("name", "csv"), ("overflow", "overflow")):
        out = os.path.join(c.dir, sub)
        r = sh([exe, "export", c.db, "--to", "csv", "--nonfinite", form, "-o", out])
        if r.returncode != 0 and "not a benchmark database" in r.stderr:
            c.skipped = r.stderr.strip().rpartition(": ")[2]  # a layout export does not read (legacy MoveIt)
            return
        if r.returncode != 0:
            raise RuntimeError(f"{c.name}: export --to csv: {r.stderr}")
        for t in TABLES:
            c.files.append((os.path.join(out, t + ".csv"), "csv", t, form))
    # JSON Lines of an export: the exported logs, converted one by one.
    logs = os.path.join(c.dir, "logs")
    r = sh([exe, "export", c.db, "--to", "log", "-o", logs])
    if r.returncode != 0:
        raise RuntimeError(f"{c.name}: export --to log: {r.stderr}")
    for form, suffix in (("null", ".jsonl"), ("overflow", ".overflow.jsonl")):
        out = os.path.join(c.dir, "runs" + suffix)
        with open(out, "w", encoding="utf-8") as joined:
            for log in sorted(os.listdir(logs)):
                r = sh([exe, "convert", os.path.join(logs, log), "--to", "jsonl", "--nonfinite", form])
                if r.returncode != 0:
                    raise RuntimeError(f"{c.name}: convert {log} --to jsonl: {r.stderr}")
                joined.write(r.stdout)
        c.files.append((out, "jsonl", "runs", form))


def build(args, c):
    c.dir = os.path.join(args.work, c.name)
    os.makedirs(c.dir)
    (build_log if c.kind == "log" else build_db)(args, c)
    return c


# Which reader reads which file. DuckDB gets the overflow form (its CSV sniffer
# types a column that starts with inf as DATE or VARCHAR); polars refuses every
# non-finite number in JSON, so it gets the null form of JSON Lines. "polars"
# infers the types from the whole file, "pandas" reads JSON Lines with
# dtype=False (spec/csv.md, spec/json.md); the -default readers take none.
REQUIRED = {
    ("csv", "name"): ("pandas", "polars", "read.csv", "readr"),
    ("csv", "overflow"): ("duckdb",),
    ("jsonl", "null"): ("pandas", "polars", "duckdb"),
    ("jsonl", "overflow"): ("pandas", "duckdb"),
}
# Read too, for the spec's table: what a reader makes of the other form, and
# with its default options.
MEASURED = {
    ("csv", "name"): ("duckdb", "polars-default"),
    ("csv", "overflow"): ("pandas", "polars", "read.csv", "readr"),
    ("jsonl", "null"): ("polars-default", "pandas-default"),
    ("jsonl", "overflow"): ("polars", "pandas-default"),
}


def readers_for(c, fmt, form):
    """(required, measured) readers of a file; the measured ones read the fixtures only."""
    measured = MEASURED[(fmt, form)] if c.name.startswith(("fixture-", "db-")) else ()
    return REQUIRED[(fmt, form)], measured


def run_readers(args, cases):
    node_files, r_files, py_files = [], [], []
    for c in cases:
        for path, fmt, _, form in c.files:
            required, measured = readers_for(c, fmt, form)
            readers = required + measured
            node = [r for r in readers if r.startswith(("polars", "duckdb"))]
            if node:
                node_files.append({"path": path, "format": fmt, "readers": node})
            if fmt == "csv" and "read.csv" in readers:
                r_files.append(path)
            for reader in readers:
                if reader.startswith("pandas"):
                    py_files.append((path, fmt, reader))
    manifest = os.path.join(args.work, "node-manifest.json")
    with open(manifest, "w") as f:
        json.dump({"files": node_files}, f)
    r_list = os.path.join(args.work, "r-files.txt")
    with open(r_list, "w") as f:
        f.write("".join(p + "\n" for p in r_files))
    node_out, r_out = os.path.join(args.work, "node-out.json"), os.path.join(args.work, "r-out.txt")
    started = time.time()
    node = subprocess.Popen(["node", os.path.join(args.node, "read_node.mjs"), manifest, node_out], cwd=args.node)
    r = subprocess.Popen(["Rscript", os.path.join(os.path.dirname(__file__), "read_r.R"), r_list, r_out])
    results, versions = {}, {"pandas": read_pandas.version()}
    for path, fmt, reader in py_files:
        try:
            results[(path, reader)] = read_pandas.read(path, fmt, default=reader == "pandas-default")
        except Exception as e:  # noqa: BLE001 - a reader's failure is a finding
            results[(path, reader)] = f"{type(e).__name__}: {e}"
    py_seconds = time.time() - started
    node.wait()
    node_seconds = time.time() - started
    r.wait()
    r_seconds = time.time() - started
    if node.returncode != 0 or r.returncode != 0:
        sys.exit(f"readers: a reader process failed (node {node.returncode}, R {r.returncode})")
    print(f"readers: {len(py_files)} reads in pandas ({py_seconds:.1f} s), {len(node_files)} files in node ({node_seconds:.1f} s), "
          f"{len(r_files)} in R ({r_seconds:.1f} s), side by side")
    compare.load_node(node_out, results, versions)
    compare.load_r(r_out, results, versions)
    return results, versions


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--benchlog", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--shared", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--node", required=True, help="folder with node_modules and read_node.mjs")
    ap.add_argument("--databases", required=True, help="the databases of the logs (databases.py)")
    ap.add_argument("--compare-only", action="store_true", help="check the readers' output of the last run again (for work on the checks)")
    args = ap.parse_args()
    for a in ("benchlog", "source", "shared", "work", "node", "databases"):
        setattr(args, a, os.path.abspath(getattr(args, a)))
    saved = os.path.join(args.work, "results.pickle")
    if args.compare_only:
        with open(saved, "rb") as f:
            cases, results, versions = pickle.load(f)
        return check(args, cases, results, versions)
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    cases = collect(args)
    started = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        cases = list(pool.map(lambda c: build(args, c), cases))
    skipped = [c for c in cases if c.skipped]
    cases = [c for c in cases if not c.skipped]
    print(f"readers: {len(cases)} logs and databases exported in {time.time() - started:.1f} s; skipped: "
          + (", ".join(f"{c.name} ({c.skipped})" for c in skipped) or "none"))
    results, versions = run_readers(args, cases)
    with open(saved, "wb") as f:
        pickle.dump((cases, results, versions), f)
    return check(args, cases, results, versions)


def check(args, cases, results, versions):
    print("readers: versions " + ", ".join(f"{k} {v}" for k, v in sorted(versions.items())))
    report = compare.report()
    for c in cases:
        truth = expected.tables(c.db)
        for path, fmt, table, form in c.files:
            text = compare.csv_text(path if fmt == "csv" else os.path.join(os.path.dirname(path), "runs.csv")
                                    if c.kind == "log" else os.path.join(c.dir, "csv", "runs.csv"))
            required, measured = readers_for(c, fmt, form)
            for reader in required + measured:
                got = results.get((path, reader), "no result")
                report.check(f"{c.name}/{os.path.relpath(path, c.dir)}", reader, fmt, form, table, truth.get(table), text, got,
                             required=reader in required)
    ok = report.summary(os.path.join(args.work, "matrix.json"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
