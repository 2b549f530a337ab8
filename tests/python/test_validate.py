"""validate() equals `benchlog validate --format json` for every fixture and corpus log."""

import pytest

import benchlog
from conftest import ALL_LOGS, INVALID, VALID, cli_validate_json, log_id


@pytest.mark.parametrize("path", ALL_LOGS, ids=log_id)
def test_same_diagnostics_as_the_cli(path):
    expected = cli_validate_json(path)
    report = benchlog.validate(path)
    assert [d.to_dict() for d in report.diagnostics] == expected["diagnostics"]
    summary = expected["files"][0]
    assert report.valid == summary["valid"]
    assert report.dialect == summary["dialect"]
    assert (report.error_count, report.warning_count, report.dropped, report.planners, report.runs) == (
        summary["errors"], summary["warnings"], summary["dropped"], summary["planners"], summary["runs"])
    assert bool(report) == report.valid
    # The content as bytes gives the same findings, named <bytes>.
    in_memory = benchlog.validate(path.read_bytes())
    assert [(d.line, d.column, d.severity, d.code, d.message) for d in in_memory.diagnostics] == [
        (d["line"], d["column"], d["severity"], d["code"], d["message"]) for d in expected["diagnostics"]]
    assert {d.file for d in in_memory.diagnostics} <= {"<bytes>"}


@pytest.mark.parametrize("path", INVALID[:20], ids=log_id)
def test_strict_and_dialect_as_the_cli(path):
    assert [d.to_dict() for d in benchlog.validate(path, strict=True).diagnostics] == cli_validate_json(path, "--strict")["diagnostics"]
    forced = benchlog.validate(path, dialect="moveit2")
    assert forced.dialect == "moveit2"
    assert [d.to_dict() for d in forced.diagnostics] == cli_validate_json(path, "--dialect", "moveit2")["diagnostics"]


def test_a_broken_log_names_its_line(tmp):
    log = tmp / "broken.log"
    writer = benchlog.LogWriter("e")
    writer.add_planner("p").add_run({"time": 1.0})
    lines = writer.to_string().split("\n")
    row = lines.index("1 runs") + 1          # the run's row: "1; "
    lines[row] = "abc; "
    log.write_text("\n".join(lines))
    report = benchlog.validate(log)
    assert not report.valid
    first = next(d for d in report.diagnostics if d.severity == "error")
    assert (first.line, first.code) == (row + 1, "E301")
    assert str(first).startswith(f"{log}:{first.line}:")


def test_unknown_dialect():
    with pytest.raises(ValueError, match="unknown dialect"):
        benchlog.validate(VALID[0], dialect="nonsense")


def test_keyword_names_are_the_issues(tmp):
    assert benchlog.validate(path=VALID[0], dialect=None, strict=False).valid
    assert benchlog.read(path=VALID[0]).runs() is not None
    assert benchlog.convert(path=VALID[0], to="csv", table="planners", output=None).startswith("experiment,planner")
    assert benchlog.merge(database=tmp / "k.db", paths=[VALID[0]], replace=False).merged == 1
