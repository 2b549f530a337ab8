"""merge() into PostgreSQL (a throwaway cluster of tests/database/postgres/cluster.sh): the same runs
as `benchlog merge` into SQLite, idempotent, and refused logs leave nothing behind."""

import csv
import shutil
import subprocess
import uuid

import pytest

import benchlog
from conftest import CORPUS, INVALID, SOURCE_DIR, VALID, cli

CLUSTER = SOURCE_DIR / "tests" / "database" / "postgres" / "cluster.sh"
LOGS = [p for p in VALID if p.name.startswith(("ompl-1.", "moveit", "robowflex"))][:6] + CORPUS[:3]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    probe = cli("merge", "-q", "-d", "postgresql:///none?host=/nonexistent", VALID[0], check=False)
    if b"without PostgreSQL" in probe.stderr:
        pytest.skip("built without PostgreSQL")
    state = tmp_path_factory.mktemp("pg") / "cluster.state"
    started = subprocess.run(["sh", CLUSTER, "start", state], capture_output=True, text=True)
    if started.returncode == 77:
        pytest.skip("no PostgreSQL server binaries: " + started.stderr)
    assert started.returncode == 0, started.stderr
    socket, user = state.read_text().split()[:2]
    yield socket, user
    subprocess.run(["sh", CLUSTER, "stop", state], capture_output=True)


def new_database(server) -> str:
    socket, user = server
    name = "py_" + uuid.uuid4().hex[:12]
    psql = shutil.which("psql")
    assert psql, "psql (postgresql-client) is missing"
    subprocess.run([psql, "-h", socket, "-U", user, "-d", "postgres", "-qc", f'CREATE DATABASE "{name}"'], check=True, capture_output=True)
    return f"postgresql:///{name}?host={socket}&port=5432&user={user}"


def export_runs(uri, tmp_path, name):
    """The runs table of a PostgreSQL database, through its SQLite export (PostgreSQL exports --to sqlite)."""
    cli("export", uri, "--to", "sqlite", "-o", tmp_path / f"{name}.db")
    cli("export", tmp_path / f"{name}.db", "--to", "csv", "-o", tmp_path / name)
    return sorted_runs(tmp_path / name)


def sorted_runs(export_dir):
    with open(export_dir / "runs.csv", newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], sorted(rows[1:])


def test_merge_into_postgresql_equals_the_cli_into_sqlite(server, tmp_path):
    uri = new_database(server)
    summary = benchlog.merge(uri, LOGS)
    assert (summary.merged, summary.rejected, summary.skipped) == (len(LOGS), 0, 0)
    cli("merge", "-q", "-d", tmp_path / "cli.db", *LOGS)
    cli("export", tmp_path / "cli.db", "--to", "csv", "-o", tmp_path / "sqlite")
    assert export_runs(uri, tmp_path, "pg") == sorted_runs(tmp_path / "sqlite")
    assert summary.runs == len(sorted_runs(tmp_path / "sqlite")[1])


def test_merging_again_adds_nothing_and_a_bad_log_leaves_no_trace(server, tmp_path):
    uri = new_database(server)
    first = benchlog.merge(uri, LOGS[:2])
    again = benchlog.merge(uri, LOGS[:2] + INVALID[:1])
    assert (again.merged, again.skipped, again.rejected, again.runs) == (0, 2, 1, 0)
    assert len(export_runs(uri, tmp_path, "pg")[1]) == first.runs


def test_merge_into_a_server_that_never_answers_raises_in_bounded_time(monkeypatch):
    """A server that accepts and never answers (no cluster needed): merge() raises
    DatabaseError naming the host and libpq's connect_timeout, not a hang."""
    import socket as sockets
    import threading
    import time

    listener = sockets.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(4)
    accepted = []
    threading.Thread(target=lambda: accepted.append(listener.accept()), daemon=True).start()
    monkeypatch.setenv("PGCONNECT_TIMEOUT", "2")
    monkeypatch.setenv("PGSSLMODE", "disable")
    monkeypatch.setenv("PGGSSENCMODE", "disable")
    probe = cli("merge", "-q", "-d", "postgresql:///none?host=/nonexistent", VALID[0], check=False)
    if b"without PostgreSQL" in probe.stderr:
        pytest.skip("built without PostgreSQL")
    start = time.monotonic()
    with pytest.raises(benchlog.DatabaseError, match=r"127\.0\.0\.1.*connect_timeout 2 s"):
        benchlog.merge(f"postgresql://benchlog@127.0.0.1:{listener.getsockname()[1]}/bench", LOGS[:1])
    assert time.monotonic() - start < 10
    listener.close()
