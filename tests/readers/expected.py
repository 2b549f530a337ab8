"""The tables of spec/csv.md as the database holds them: what each CSV table and
the JSON Lines of a log or of an export must load as, column by column.

A database (benchlog merge of a log, or a database given to benchlog export) is
the truth for every value it can hold; SQLite holds no NaN (the writers store
NULL), so where the database has NULL the CSV text tells NaN from missing.
"""
import math
import sqlite3

FIXED_EXPERIMENT_COLUMNS = 12  # id + the 11 columns before the experiment properties


def kind_of_declared(declared):
    """The value kind of a declared column type, as the readers must type it."""
    t = (declared or "").upper()
    if t.startswith("BOOLEAN"):
        return "boolean"
    if t.startswith("ENUM"):
        return "enum"
    if "INT" in t:
        return "integer"
    if any(w in t for w in ("REAL", "DOUB", "FLOA")):
        return "real"
    return "text"


def number_of(value, kind):
    """A stored value as the number the CSV writer makes of it (a reference
    database may hold '-nan', '-inf', '0,5' or 'true' as text)."""
    if value is None:
        return None
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value) if kind == "real" else value
    text = str(value)
    if kind == "boolean" and text in ("true", "false"):
        return 1 if text == "true" else 0
    try:
        return int(text) if kind != "real" else float(text.replace(",", "."))
    except ValueError:
        try:
            x = float(text.replace(",", "."))
        except ValueError:
            return text  # not of its type: written as text
        return int(x) if kind != "real" and x.is_integer() else x


class table:
    """Columns (name, kind) and rows (lists of values, None = missing)."""

    def __init__(self, columns, rows):
        self.columns = columns
        self.rows = rows


def _columns(db, name):
    return [(r[1], r[2]) for r in db.execute(f'PRAGMA table_info("{name}")')]


def _value(v, kind):
    return number_of(v, kind) if kind != "text" else v


def runs_and_progress(db):
    """runs.csv and progress.csv of `benchlog export` (experiments by id, runs
    by id; progress rows by run, in insertion order)."""
    exp_name = dict(db.execute("SELECT id, name FROM experiments"))
    planner_name = dict(db.execute("SELECT id, name FROM plannerConfigs"))
    run_cols = _columns(db, "runs")
    props = run_cols[3:]
    kinds = [kind_of_declared(t) for _, t in props]
    runs = []
    index_of_run = {}
    runs_of = {}
    for row in db.execute("SELECT * FROM runs ORDER BY experimentid, id"):
        rid, eid, pid = row[0], row[1], row[2]
        # `run` numbers the runs of a planner in its experiment, across the blocks of
        # consecutive runs that an export writes (spec/csv.md).
        planner = (eid, planner_name.get(pid))
        index = runs_of.get(planner, 0)
        runs_of[planner] = index + 1
        index_of_run[rid] = (exp_name.get(eid), planner_name.get(pid), index)
        runs.append([exp_name.get(eid), planner_name.get(pid), index] + [_value(v, k) for v, k in zip(row[3:], kinds)])
    # experimentid is checked by tests/tools/csv_identity.py (a log's JSON Lines number it from 1).
    run_table = table([("experiment", "text"), ("planner", "text"), ("run", "integer")] + [(n, k) for (n, _), k in zip(props, kinds)], runs)

    prog_cols = _columns(db, "progress")
    pkinds = [kind_of_declared(t) for _, t in prog_cols[1:]]
    samples = []
    rows = db.execute("SELECT progress.* FROM progress JOIN runs ON runs.id = progress.runid ORDER BY runs.experimentid, runs.id, progress.rowid").fetchall()
    for row in rows:
        e, p, i = index_of_run[row[0]]
        samples.append([e, p, i] + [_value(v, k) for v, k in zip(row[1:], pkinds)])
    prog_table = table([("experiment", "text"), ("planner", "text"), ("run", "integer")] + [(n, k) for (n, _), k in zip(prog_cols[1:], pkinds)], samples)
    return run_table, prog_table


def experiments(db):
    cols = _columns(db, "experiments")
    kinds = [kind_of_declared(t) for _, t in cols]
    rows = [[_value(v, k) for v, k in zip(row, kinds)] for row in db.execute("SELECT * FROM experiments ORDER BY id")]
    return table([(n, k) for (n, _), k in zip(cols, kinds)], rows)


def tables(path):
    """{"runs", "progress", "experiments"} of a database file."""
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        runs, progress = runs_and_progress(db)
        return {"runs": runs, "progress": progress, "experiments": experiments(db)}
    finally:
        db.close()


def is_nan(x):
    return isinstance(x, float) and math.isnan(x)
