"""read(): the tables equal `benchlog convert --to csv` and the database `benchlog merge`
builds; to_dict() equals `benchlog convert --to json`."""

import csv
import io
import json
import math
import sqlite3
import sys

import pandas as pd
import pytest

import benchlog
from conftest import CORPUS, INVALID, SOURCE_DIR, VALID, cli, is_valid, log_id

csv.field_size_limit(sys.maxsize)   # setup and cpuinfo texts
READABLE = [p for p in VALID + CORPUS if is_valid(p)]
TABLES = {"runs": "runs", "progress": "progress", "planners": "planners", "experiments": "experiment_table"}


def csv_table(path, table):
    text = cli("convert", path, "--to", "csv", "--table", table).stdout.decode("utf-8", "surrogateescape")
    rows = list(csv.reader(io.StringIO(text, newline="")))
    return rows[0], rows[1:]


def same_cell(value, text, dtype, labels=None) -> bool:
    """A DataFrame cell against its CSV field (spec/csv.md: empty = missing, nan/inf as words);
    an ENUM cell (a category) against the description of the CSV's index."""
    if dtype == "category":
        return (value is pd.NA or value != value) if text == "" else value == labels[int(text)]
    if dtype == "float64":
        if text == "":
            return math.isnan(value)
        expected = float(text)
        return value == expected or (math.isnan(value) and math.isnan(expected))
    if text == "":
        return value is None or value is pd.NA
    if dtype == "Int64":
        return value is not pd.NA and int(text) == value
    if dtype == "boolean":   # a run property 0/1, a planner parameter true/false
        return value is not pd.NA and (text in ("1", "true")) == bool(value)
    return value == text


def enum_labels(log) -> dict:
    return {e["name"]: e["values"] for e in log.to_dict()["enums"] or []}


def run_indices(frame) -> list:
    return frame.groupby("planner", sort=False).cumcount().tolist()


@pytest.mark.parametrize("path", READABLE, ids=log_id)
def test_tables_equal_the_csv(path):
    log = benchlog.read(path)
    labels = enum_labels(log)
    for table, method in TABLES.items():
        frame = getattr(log, method)()
        header, rows = csv_table(path, table)
        keys = ["id"] if table == "experiments" else ["experimentid", "experiment", "planner"] + (["run"] if table in ("runs", "progress") else [])
        assert list(frame.columns[:len(keys)]) == keys, table   # the keys of spec/csv.md, first
        assert set(frame["id" if table == "experiments" else "experimentid"]) <= {1}
        if table == "runs":
            assert frame["run"].tolist() == run_indices(frame)
        frame = frame.drop(columns=[k for k in keys if k not in header])   # keys a CSV writer without them lacks
        assert list(frame.columns) == header, table
        assert len(frame) == len(rows), table
        for k, name in enumerate(header):
            column = frame[name]
            dtype = str(column.dtype)
            assert dtype in ("float64", "Int64", "boolean", "object", "category"), (table, name, dtype)
            values = column.tolist() if dtype in ("object", "category") else list(column.array)
            for i, value in enumerate(values):
                assert same_cell(value, rows[i][k], dtype, labels.get(name)), f"{table}.{name} row {i}: {value!r} vs CSV {rows[i][k]!r}"


@pytest.mark.parametrize("path", READABLE, ids=log_id)
def test_runs_equal_the_merged_database(path, tmp):
    database = tmp / "merged.db"
    cli("merge", "-q", "-d", database, path)
    with sqlite3.connect(database) as db:
        cursor = db.execute("SELECT p.name, r.* FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY r.id")
        columns = [c[0] for c in cursor.description][4:]   # planner name, id, experimentid, plannerid
        rows = cursor.fetchall()
    log = benchlog.read(path)
    labels = enum_labels(log)
    runs = log.runs().drop(columns=["experimentid", "run"])
    assert list(runs.columns[2:]) == columns
    assert len(runs) == len(rows)
    assert runs["planner"].tolist() == [r[0] for r in rows]
    for k, name in enumerate(columns):
        column = runs[name]
        category = str(column.dtype) == "category"
        values = column.tolist() if str(column.dtype) in ("object", "category") else list(column.array)
        for i, value in enumerate(values):
            stored = rows[i][4 + k]
            if category:   # the database stores the index, the DataFrame its description
                assert (value != value) if stored is None else value == labels[name][stored], f"{name} row {i}"
                continue
            missing = value is None or value is pd.NA or (isinstance(value, float) and not math.isfinite(value))
            if stored is None:
                # The reference stores nan and inf as NULL; a missing value is NULL.
                assert missing, f"{name} row {i}: {value!r}, NULL in the database"
                continue
            assert not missing, f"{name} row {i}: {value!r}, {stored!r} in the database"
            if isinstance(stored, str):
                assert value == stored, f"{name} row {i}"
            else:
                assert float(value) == float(stored), f"{name} row {i}: {value!r} vs {stored!r}"


@pytest.mark.parametrize("path", READABLE, ids=log_id)
def test_to_dict_is_the_json_document(path):
    expected = json.loads(cli("convert", path, "--to", "json").stdout)
    assert benchlog.read(path).to_dict() == expected


def test_dtypes_follow_the_declared_types():
    log = benchlog.read(SOURCE_DIR / "fixtures" / "valid" / "ompl-2.0.log")
    dtypes = {name: str(t) for name, t in log.runs().dtypes.items()}
    assert dtypes["experiment"] == "object" and dtypes["planner"] == "object"
    assert dtypes["time"] == "float64" and dtypes["best_cost"] == "float64"
    assert dtypes["iterations"] == "Int64" and dtypes["status"] == "category"
    assert dtypes["solved"] == "boolean"
    assert math.isinf(log.runs()["solution_clearance"][0])
    (experiment,) = log.experiments
    assert experiment.name == "motion_benchmaker"
    assert experiment.properties["robot"] == "panda"
    assert experiment.planners[0]["name"] == "geometric_BITstar"
    assert log.experiment_table()["version"][0] == "OMPL 2.0.2"


@pytest.mark.parametrize("path", INVALID[:25], ids=log_id)
def test_an_invalid_log_raises_with_the_validators_diagnostics(path):
    report = benchlog.validate(path)
    if report.valid:
        pytest.skip("valid apart from warnings")
    with pytest.raises(benchlog.InvalidLogError) as caught:
        benchlog.read(path)
    assert [d.to_dict() for d in caught.value.diagnostics] == [d.to_dict() for d in report.diagnostics]
    assert str(caught.value) == str(next(d for d in report.diagnostics if d.severity == "error"))


def test_every_public_name_has_a_docstring_and_a_stub():
    stub = (SOURCE_DIR / "python" / "benchlog" / "__init__.pyi").read_text()
    for name in benchlog.__all__:
        if name == "__version__":
            continue
        obj = getattr(benchlog, name)
        assert (obj.__doc__ or "").strip(), name
        assert f"class {name}" in stub or f"def {name}(" in stub, name
    assert "Parse and validate" in benchlog.read.__doc__
    assert benchlog.__version__.count(".") == 2
