#!/usr/bin/python3
"""No column of any table of the databases built from the fixtures and the corpus
holds two storage classes (integer and real together aside): Planner Arena's
Python version reads every table with polars read_database(...,
infer_schema_length=None), which fails on a column of text and numbers, and
DuckDB's sqlite scanner raises a mismatch error for them.

  storage_classes.py LIST   (one database path per line)
"""
import sqlite3
import sys


def mixed_columns(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        tables = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'")]
        for table in tables:
            for column in [r[1] for r in db.execute(f'PRAGMA table_info("{table}")')]:
                classes = {r[0] for r in db.execute(f'SELECT DISTINCT typeof("{column}") FROM "{table}"')} - {"null"}
                if len(classes - {"integer", "real"}) > 0 and len(classes) > 1:
                    yield table, column, sorted(classes)
    finally:
        db.close()


def main():
    with open(sys.argv[1]) as f:
        paths = [line.strip() for line in f if line.strip()]
    bad = 0
    columns = 0
    for path in paths:
        for table, column, classes in mixed_columns(path):
            print(f"FAIL {path}: {table}.{column} holds {', '.join(classes)}")
            bad += 1
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        columns += sum(len(db.execute(f'PRAGMA table_info("{t}")').fetchall()) for (t,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'"))
        db.close()
    print(f"storage classes: {len(paths)} databases, {columns} columns, {bad} with two storage classes")
    return 1 if bad or not paths else 0


if __name__ == "__main__":
    sys.exit(main())
