"""Shared helpers of the pytest suites of the Python module (tests/python/CMakeLists.txt sets the paths)."""

import json
import os
import pathlib
import sqlite3
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ["BENCHLOG_SOURCE_DIR"])
BINARY_DIR = pathlib.Path(os.environ["BENCHLOG_BINARY_DIR"])
SHARED_DIR = pathlib.Path(os.environ.get("BENCHLOG_SHARED_DIR", SOURCE_DIR.parent / "shared"))
BENCHLOG = os.environ["BENCHLOG_EXE"]
PRODUCE = os.environ.get("BENCHLOG_PRODUCE", "")


def logs_in(folder: pathlib.Path):
    return sorted(folder.glob("*.log")) if folder.is_dir() else []


VALID = logs_in(SOURCE_DIR / "fixtures" / "valid")
INVALID = logs_in(SOURCE_DIR / "fixtures" / "invalid")
CORPUS = logs_in(SHARED_DIR / "corpus" / "public") + logs_in(SHARED_DIR / "corpus" / "dialects")
ALL_LOGS = VALID + INVALID + CORPUS


def log_id(path: pathlib.Path) -> str:
    return f"{path.parent.name}/{path.name}"


def cli(*args, check=True, **kwargs) -> subprocess.CompletedProcess:
    """Runs the benchlog command built with this module."""
    r = subprocess.run([BENCHLOG, *map(str, args)], capture_output=True, **kwargs)
    if check and r.returncode != 0:
        raise AssertionError(f"benchlog {' '.join(map(str, args))} exited {r.returncode}:\n{r.stderr.decode(errors='replace')}")
    return r


def cli_validate_json(path, *flags) -> dict:
    r = cli("validate", "--format", "json", *flags, path, check=False)
    assert r.returncode in (0, 1), r.stderr
    return json.loads(r.stdout)


def is_valid(path) -> bool:
    return cli("validate", "-q", path, check=False).returncode == 0


def tables(database) -> dict:
    """{table: (columns, rows)} of an SQLite database, rows in rowid order."""
    with sqlite3.connect(database) as db:
        names = [n for (n,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name")]
        out = {}
        for name in names:
            cursor = db.execute(f'SELECT * FROM "{name}"')
            out[name] = ([c[0] for c in cursor.description], cursor.fetchall())
        return out


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
