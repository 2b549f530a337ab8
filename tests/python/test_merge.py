"""merge() builds the database `benchlog merge` builds, table by table, with its guarantees."""

import sqlite3

import pytest

import benchlog
from conftest import CORPUS, INVALID, SOURCE_DIR, VALID, cli, tables

# Valid logs of several producers, an invalid one in the middle (rejected, the others merge).
LOGS = [p for p in VALID if p.name.startswith(("ompl-", "moveit", "robowflex", "edge-nonfinite", "produce-"))][:12] + INVALID[:1] + CORPUS[:6]


def comparable(database):
    """The tables without what differs by run: the merge time of benchlog_logs."""
    out = tables(database)
    if "benchlog_logs" in out:
        columns, rows = out["benchlog_logs"]
        keep = [i for i, c in enumerate(columns) if c != "merged_at"]
        out["benchlog_logs"] = ([columns[i] for i in keep], [tuple(r[i] for i in keep) for r in rows])
    return out


def test_merge_equals_the_cli_table_by_table(tmp):
    mine, theirs = tmp / "python.db", tmp / "cli.db"
    summary = benchlog.merge(mine, LOGS)
    r = cli("merge", "-q", "-d", theirs, *LOGS, check=False)
    assert r.returncode == 1   # a log was rejected
    assert comparable(mine) == comparable(theirs)
    with sqlite3.connect(theirs) as db:
        (runs,) = db.execute("SELECT COUNT(*) FROM runs").fetchone()
        (logs,) = db.execute("SELECT COUNT(*) FROM benchlog_logs").fetchone()
    assert (summary.merged, summary.rejected, summary.skipped, summary.runs) == (logs, 1, 0, runs)
    assert [r.file for r in summary.logs] == [str(p) for p in LOGS]
    rejected = [r for r in summary.logs if r.outcome == "rejected"]
    assert len(rejected) == 1 and rejected[0].diagnostics[0].severity == "error"
    assert rejected[0].diagnostics[0].to_dict() == benchlog.validate(rejected[0].file).diagnostics[0].to_dict()


def test_merging_again_adds_nothing(tmp):
    database = tmp / "results.db"
    first = benchlog.merge(database, VALID[:5])
    before = comparable(database)
    again = benchlog.merge(database, VALID[:5])
    assert (again.merged, again.skipped, again.runs) == (0, first.merged, 0)
    assert {r.outcome for r in again.logs} == {"duplicate"}
    assert comparable(database) == before
    # allow_duplicates merges the same content once more, as --allow-duplicates.
    assert benchlog.merge(database, VALID[:1], allow_duplicates=True).merged == 1


def test_replace_needs_every_log(tmp):
    database = tmp / "results.db"
    benchlog.merge(database, VALID[:2])
    before = comparable(database)
    with pytest.raises(benchlog.InvalidLogError) as caught:
        benchlog.merge(database, [VALID[3], INVALID[0]], replace=True)
    assert caught.value.diagnostics and caught.value.summary.rejected == 1
    assert comparable(database) == before
    assert sorted(p.name for p in tmp.iterdir()) == ["results.db"]   # no temporary left
    summary = benchlog.merge(database, [VALID[3]], replace=True)
    assert summary.replaced and summary.merged == 1
    cli_db = tmp / "cli.db"
    cli("merge", "-q", "-d", cli_db, VALID[3])
    assert comparable(database) == comparable(cli_db)


def test_a_target_to_migrate_is_refused(tmp):
    # A database of OMPL's 1.x reader (fixtures/db): `benchlog merge` refuses it too.
    target = tmp / "old.db"
    with sqlite3.connect(target) as db:
        db.executescript((SOURCE_DIR / "fixtures" / "db" / "ompl-1.x.sql").read_text())
    assert cli("merge", "-q", "-d", target, VALID[0], check=False).returncode == 1
    before = target.read_bytes()
    with pytest.raises(benchlog.DatabaseError, match="migrate"):
        benchlog.merge(target, [VALID[0]])
    assert target.read_bytes() == before


def test_a_database_failure_raises(tmp):
    (tmp / "not-a-dir").write_text("")
    with pytest.raises(benchlog.DatabaseError) as caught:
        benchlog.merge(tmp / "not-a-dir" / "x.db", VALID[:1])
    assert caught.value.summary.database_failed


def test_a_database_input_is_merged_whole(tmp):
    # As `benchlog merge -d b.db a.db` (benchlog::migrate): storage::merge_into for both.
    database = tmp / "a.db"
    first = benchlog.merge(database, VALID[:1])
    summary = benchlog.merge(tmp / "b.db", [database])
    assert (summary.merged, summary.runs) == (1, first.runs)
    assert summary.logs[0].file == str(database) and summary.logs[0].outcome == "merged"

def test_log_result_warnings_are_a_list_like_reports(tmp):
    # Three comma decimals (W408): stored as numbers, said in the LogResult as in the Report.
    log = SOURCE_DIR / "fixtures" / "valid" / "edge-comma-decimal.log"
    summary = benchlog.merge(tmp / "a.db", [log])
    (result,) = summary.logs
    report = benchlog.validate(log)
    assert [d.code for d in result.warnings] == ["W408"] * 3
    assert all(d.severity == "warning" for d in result.warnings)
    assert result.warnings == [d for d in result.diagnostics if d.severity == "warning"]
    assert result.warning_count == report.warning_count >= len(result.warnings)


def test_reprs_count_runs_in_words(tmp):
    one = benchlog.LogWriter("plural")
    one.add_planner("geometric_RRT").add_run({"time": 0.5, "solved": True})
    path = tmp / "one.log"
    one.write(path)
    summary = benchlog.merge(tmp / "a.db", [path])
    assert repr(summary.logs[0]) == f"<benchlog.LogResult {path}: merged, 1 run>"
    assert repr(summary) == f"<benchlog.MergeSummary {tmp / 'a.db'}: 1 merged (1 run), 0 skipped, 0 rejected>"
    again = benchlog.merge(tmp / "b.db", [path, VALID[0]])
    assert f"merged ({again.runs} runs)" in repr(again) and again.runs != 1
