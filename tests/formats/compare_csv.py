"""Differential check of `benchlog convert --to csv` against the database that
ompl_benchmark_statistics built from the same log.

usage: compare_csv.py (DB RUNS.csv PROGRESS.csv)...    exit 0 equal, 1 differences
Loads the CSV with Python's csv module and, when installed, with pandas.read_csv
(default options), and compares every value with the runs and progress tables.
"""
import csv
import math
import sqlite3
import sys

problems = []

def same(db_value, field):
    # The reference stores nan and inf as NULL; benchlog writes them.
    if db_value is None:
        return field in ("", "NaN", "inf")
    if isinstance(db_value, str):
        # Text the reference left in a numeric column: -nan, -inf, true/false.
        spelled = {"-nan": "NaN", "nan": "NaN", "-inf": "-inf", "Infinity": "inf", "-Infinity": "-inf", "true": "1", "false": "0"}
        # A comma decimal (OMPL 1.2-1.4.1 under a comma locale) stays text in the database.
        return field == db_value or field == spelled.get(db_value) or field == db_value.replace(",", ".")
    if field == "":
        return False
    return float(field) == float(db_value)

def compare(db, table, csv_path, key_columns):
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    if table == "progress":
        # The reference keeps the first sample of a run at a given time.
        seen, kept, current, keep = set(), [], None, []
        for row in body:
            if tuple(row[:4]) != current:
                current, seen = tuple(row[:4]), set()
            keep.append(row[4] not in seen)
            if keep[-1]:
                seen.add(row[4])
                kept.append(row)
        body = kept
    cursor = db.execute(f"SELECT * FROM {table} ORDER BY rowid")
    columns = [d[0] for d in cursor.description]
    values = cursor.fetchall()
    skip = {"runs": 3, "progress": 1}[table]
    if header[key_columns:] != columns[skip:]:
        problems.append(f"{csv_path}: columns {header[key_columns:]} != {columns[skip:]}")
        return
    if len(body) != len(values):
        problems.append(f"{table}: {len(body)} rows != {len(values)} in the database")
        return
    for r, (row, value) in enumerate(zip(body, values)):
        if table == "runs" and row[0] != str(value[1]):
            problems.append(f"runs row {r}: experimentid {row[0]!r} != the database's {value[1]!r}")
        for c, name in enumerate(columns[skip:]):
            if not same(value[skip + c], row[key_columns + c]):
                problems.append(f"{table} row {r} {name}: csv {row[key_columns + c]!r} != db {value[skip + c]!r}")
    try:
        import pandas
    except ImportError:
        return
    frame = pandas.read_csv(csv_path)
    if table == "progress" and not all(keep):
        frame = frame.loc[[k for k, kept in enumerate(keep) if kept]].reset_index(drop=True)
    if list(frame.columns) != header:
        problems.append(f"{table}: pandas columns {list(frame.columns)}")
    for c, name in enumerate(columns[skip:]):
        column = frame[header[key_columns + c]]
        for r, value in enumerate(values):
            v = value[skip + c]
            got = column.iloc[r]
            if v is None or isinstance(v, str):
                continue
            # pandas' default float parser is not correctly rounded: 1 ulp off for some 17-digit texts.
            if isinstance(got, str) or not math.isclose(float(got), float(v), rel_tol=4e-16, abs_tol=0):
                problems.append(f"{table} row {r} {name}: pandas {got!r} ({column.dtype}) != db {v!r}")

arguments = sys.argv[1:]
for k in range(0, len(arguments), 3):
    db = sqlite3.connect(arguments[k])
    before = len(problems)
    # experimentid, experiment, planner, run before the properties (spec/csv.md).
    compare(db, "runs", arguments[k + 1], 4)
    compare(db, "progress", arguments[k + 2], 4)
    if len(problems) > before:
        problems.insert(before, f"in {arguments[k]} vs {arguments[k + 1]}:")
for p in problems[:40]:
    print(p)
sys.exit(1 if problems else 0)
