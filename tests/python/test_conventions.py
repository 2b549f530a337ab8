"""The module behaves as Python does (issue 22, item 4): OSError subclasses for files,
InvalidLogError only for content, lists of Diagnostic, readable reprs, LogWriter as a
context manager, no typing names, typed planner parameters, ENUM columns as Categoricals,
runs() joinable with progress(), paths for read() and content for parse(), and an
ImportError that names the interpreter."""

import errno
import os
import pathlib
import sqlite3
import subprocess
import sys

import pandas as pd
import pytest

import benchlog
from conftest import CORPUS, INVALID, SHARED_DIR, SOURCE_DIR, VALID

OMPL_LOG = SOURCE_DIR / "fixtures" / "valid" / "ompl-2.0.log"
ON_FILES = {
    "read": lambda p: benchlog.read(p),
    "validate": lambda p: benchlog.validate(p),
    "convert": lambda p: benchlog.convert(p, to="csv"),
}


def small_log(name="conventions"):
    log = benchlog.LogWriter(name)
    planner = log.add_planner("p_RRT", {"range": 0.282843, "max_nearest_neighbors": 8, "name": "rrt", "flag": True})
    planner.add_run({"time": 0.5}).set_status(benchlog.PlannerStatus.EXACT_SOLUTION).add_progress(0.1, {"cost": 2.0}).add_progress(0.2, {"cost": 1.0})
    planner.add_run({"time": 1.0}).set_status(benchlog.PlannerStatus.TIMEOUT).add_progress(0.5, {"cost": 3.0})
    planner.add_run({"time": 1.0})   # no status: a missing category
    log.add_planner("q_PRM").add_run({"time": 0.25}).set_status(benchlog.PlannerStatus.ABORT).add_progress(0.1, {"cost": 9.0})
    return log


def check_os_error(caught, kind, code, path):
    e = caught.value
    assert type(e) is kind and isinstance(e, OSError) and not isinstance(e, benchlog.InvalidLogError)
    assert e.errno == code and e.filename == os.fspath(path), (e.errno, e.filename)


@pytest.mark.parametrize("call", sorted(ON_FILES))
def test_missing_file_and_directory(call, tmp):
    with pytest.raises(FileNotFoundError) as caught:
        ON_FILES[call](tmp / "missing.log")
    check_os_error(caught, FileNotFoundError, errno.ENOENT, tmp / "missing.log")
    with pytest.raises(IsADirectoryError) as caught:
        ON_FILES[call](tmp)
    check_os_error(caught, IsADirectoryError, errno.EISDIR, tmp)


def test_merge_opens_every_log_before_merging(tmp):
    database = tmp / "m.db"
    with pytest.raises(FileNotFoundError) as caught:
        benchlog.merge(database, [OMPL_LOG, tmp / "missing.log"])
    check_os_error(caught, FileNotFoundError, errno.ENOENT, tmp / "missing.log")
    assert not database.exists()   # nothing merged, not even the schema
    with pytest.raises(IsADirectoryError):
        benchlog.merge(database, [tmp])
    assert benchlog.merge(database, OMPL_LOG).merged == 1


def unreadable_script(path) -> str:
    return ("import benchlog, errno\n"
            f"for call in (benchlog.read, benchlog.validate, benchlog.convert, lambda p: benchlog.merge({str(path)!r} + '.db', [p])):\n"
            "    try:\n"
            f"        call({str(path)!r})\n"
            "    except PermissionError as e:\n"
            f"        assert e.errno == errno.EACCES and e.filename == {str(path)!r}, e\n"
            "    else:\n"
            "        raise AssertionError('no PermissionError')\n"
            "print('ok')\n")


def test_unreadable_file_is_a_permission_error(tmp):
    # Root reads any file: the check runs as nobody then, on a file only root may read.
    folder = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"benchlog-permission-{os.getpid()}"
    folder.mkdir(exist_ok=True)
    try:
        folder.chmod(0o777)
        log = folder / "secret.log"
        log.write_bytes(OMPL_LOG.read_bytes())
        log.chmod(0)
        kwargs = {}
        if os.geteuid() == 0:
            kwargs["user"] = 65534
            probe = subprocess.run([sys.executable, "-c", "import benchlog"], capture_output=True, env=os.environ, **kwargs)
            if probe.returncode != 0:   # a build tree under a folder only root may enter
                pytest.skip(f"run as root, and user nobody cannot import the module: {probe.stderr.decode()[-200:]}")
        r = subprocess.run([sys.executable, "-c", unreadable_script(log)], capture_output=True, text=True, env=os.environ, **kwargs)
        assert r.returncode == 0 and r.stdout == "ok\n", r.stderr
    finally:
        for f in folder.iterdir():
            f.unlink()
        folder.rmdir()


def test_writing_where_one_cannot_is_an_os_error(tmp):
    log = small_log()
    with pytest.raises(FileNotFoundError) as caught:
        log.write("/nonexistent/x.log")
    check_os_error(caught, FileNotFoundError, errno.ENOENT, "/nonexistent/x.log")
    with pytest.raises(IsADirectoryError) as caught:
        log.write(tmp)
    check_os_error(caught, IsADirectoryError, errno.EISDIR, tmp)
    assert [p.name for p in tmp.iterdir()] == []   # no temporary file left
    source = tmp / "a.log"
    log.write(source)
    with pytest.raises(FileNotFoundError) as caught:
        benchlog.convert(source, to="csv", output=tmp / "no" / "a.csv")
    check_os_error(caught, FileNotFoundError, errno.ENOENT, tmp / "no" / "a.csv")


def test_read_failures_after_open_are_os_errors(tmp):
    # /proc/self/mem opens but reading its offset 0 fails (EIO).
    for call in ("read", "validate", "convert"):
        with pytest.raises(OSError) as caught:
            ON_FILES[call]("/proc/self/mem")
        check_os_error(caught, OSError, errno.EIO, "/proc/self/mem")
    # Beyond the parser's size limit (64 GiB, spec/robustness.md): a sparse file.
    huge = tmp / "huge.log"
    with open(huge, "wb") as f:
        f.write(small_log().to_string().encode())
        try:
            f.truncate((64 << 30) + 1)
        except OSError:
            pytest.skip("no sparse files here")
    for call in ("read", "validate", "convert"):
        with pytest.raises(OSError) as caught:
            ON_FILES[call](huge)
        check_os_error(caught, OSError, errno.EIO, huge)
        assert "exceeds the limit" in str(caught.value)


def test_content_errors_stay_invalid_log_errors(tmp):
    broken = tmp / "broken.log"
    broken.write_text(small_log().to_string().replace("\n1 planners\n", "\n3 planners\n").replace("\n2 planners\n", "\n3 planners\n"))
    with pytest.raises(benchlog.InvalidLogError) as caught:
        benchlog.read(broken)
    assert not isinstance(caught.value, OSError) and caught.value.diagnostics
    assert not benchlog.validate(broken).valid


def sqlite_database(path):
    with sqlite3.connect(path) as db:
        db.execute("CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT)")
    return path


def test_an_sqlite_database_is_not_a_log(tmp):
    databases = [sqlite_database(tmp / "results.db")] + sorted((SHARED_DIR / "corpus" / "public-db").glob("*.db"))[:1]
    for database in databases:
        for call in (benchlog.read, lambda p: benchlog.convert(p, to="csv"), lambda p: benchlog.parse(pathlib.Path(p).read_bytes())):
            with pytest.raises(benchlog.InvalidLogError, match="an SQLite database, not a log"):
                call(database)
        report = benchlog.validate(database)   # a Report, as for any content
        assert not report.valid and report.errors


def test_binary_data_is_not_a_log(tmp):
    binary = tmp / "data.bin"
    binary.write_bytes(bytes(range(256)) * 64)
    with pytest.raises(benchlog.InvalidLogError) as caught:
        benchlog.read(binary)
    (first,) = [d for d in caught.value.diagnostics if d.severity == "error"][:1]
    if first.code != "E003":
        pytest.skip(f"libformat without binary-input detection (E003); it says {first}")
    assert "binary" in first.message


def test_report_lists_its_errors_and_warnings():
    seen = set()
    for path in INVALID:
        report = benchlog.validate(path)
        assert all(isinstance(d, benchlog.Diagnostic) for d in report.errors + report.warnings)
        assert report.errors == [d for d in report.diagnostics if d.severity == "error"]
        assert report.warnings == [d for d in report.diagnostics if d.severity == "warning"]
        if report.dropped == 0:
            assert (len(report.errors), len(report.warnings)) == (report.error_count, report.warning_count)
        else:
            assert len(report.errors) + len(report.warnings) <= report.error_count + report.warning_count
        seen.update(d.severity for d in report.diagnostics)
    assert {"error", "warning"} <= seen


def test_reprs_are_readable(tmp):
    path = tmp / "r.log"
    writer = small_log("reprs")
    assert repr(writer) == "<benchlog.LogWriter 'reprs': 2 planners, 4 runs>"
    writer.write(path)
    log = benchlog.read(path)
    assert repr(log) == f"<benchlog.Log {path}: experiment 'reprs' (ompl), 2 planners, 4 runs>"
    assert repr(log.report) == f"<benchlog.Report {path}: valid, ompl, 2 planners, 4 runs, 0 errors, 0 warnings>"
    broken = benchlog.validate(b"Experiment x\n")
    (d,) = broken.errors[:1]
    assert repr(d) == f"<benchlog.Diagnostic {d}>" and d.code in repr(d) and d.message in repr(d)
    summary = benchlog.merge(tmp / "r.db", [path])
    assert repr(summary) == f"<benchlog.MergeSummary {tmp / 'r.db'}: 1 merged (4 runs), 0 skipped, 0 rejected>"
    for obj in (writer, log, log.report, d, summary, summary.logs[0], log.experiments[0]):
        assert "object at 0x" not in repr(obj)


def test_log_writer_as_a_context_manager(tmp):
    target = tmp / "ctx.log"
    with benchlog.LogWriter("ctx", target) as log:
        assert repr(log) == f"<benchlog.LogWriter 'ctx' -> {target}: 0 planners, 0 runs>"
        log.set_total_time(1.0).add_planner("p").add_run({"time": 1.0})
        assert not target.exists()   # written when the block ends
    assert target.read_text() == log.to_string()
    assert log.path == target

    # An exception in the block: nothing written, the old file untouched, the exception goes on.
    with pytest.raises(KeyError):
        with benchlog.LogWriter("ctx2", target) as log:
            log.add_planner("p").add_run({"time": 2.0})
            raise KeyError("stop")
    assert benchlog.read(target).experiments[0].name == "ctx"
    # A log that would be invalid: ValueError at the end of the block, nothing written.
    with pytest.raises(ValueError, match="mode"):
        with benchlog.LogWriter("ctx3", target) as log:
            log.add_planner("p").add_run({"mode": benchlog.EnumIndex(3)})
    assert benchlog.read(target).experiments[0].name == "ctx"
    with pytest.raises(FileNotFoundError):
        with benchlog.LogWriter("ctx4", "/nonexistent/ctx.log") as log:
            log.add_planner("p").add_run({"time": 1.0})
    with pytest.raises(ValueError, match="path"):
        with benchlog.LogWriter("no path"):
            pass


def test_no_typing_names_in_the_namespace():
    public = {n for n in dir(benchlog) if not n.startswith("_")}
    assert not public & {"Any", "Dict", "List", "Optional", "Sequence", "Tuple", "Union", "PathLike"}
    assert public == set(benchlog.__all__) - {"__version__"}


def test_planner_parameters_are_typed(tmp):
    log = benchlog.parse(small_log().to_string())
    parameters = log.experiments[0].planners[0]["parameters"]
    # The writer writes True as 1, as OMPL does: it reads back as the integer it is.
    assert parameters == {"range": 0.282843, "max_nearest_neighbors": 8, "name": "rrt", "flag": 1}
    assert [type(parameters[k]) for k in ("range", "max_nearest_neighbors", "name")] == [float, int, str]
    planners = log.planners()
    assert {k: str(t) for k, t in planners.dtypes.items()} == {
        "experimentid": "Int64", "experiment": "object", "planner": "object", "flag": "Int64", "max_nearest_neighbors": "Int64", "name": "object", "range": "float64"}
    text = small_log().to_string().replace("flag = 1", "flag = true")
    assert benchlog.parse(text).experiments[0].planners[0]["parameters"]["flag"] is True
    assert str(benchlog.parse(text).planners()["flag"].dtype) == "boolean"
    corpus = sorted((SHARED_DIR / "corpus" / "public").glob("FraPis23*.log"))
    for path in corpus:   # an OMPL log: range = 5.60421 and the like
        ranges = [p["parameters"]["range"] for p in benchlog.read(path).experiments[0].planners if "range" in p["parameters"]]
        assert ranges and all(isinstance(r, float) for r in ranges)


def test_enum_columns_are_categoricals_with_the_logs_labels(tmp):
    log = benchlog.parse(small_log().to_string())
    status = log.runs()["status"]
    assert str(status.dtype) == "category"
    declared = {e["name"]: e["values"] for e in log.to_dict()["enums"]}["status"]
    assert list(status.cat.categories) == list(dict.fromkeys(declared))
    assert status.iloc[:2].tolist() == ["Exact solution", "Timeout"] and pd.isna(status.iloc[2])
    assert status.iloc[3] == declared[int(benchlog.PlannerStatus.ABORT)]
    # Another ENUM, with its own enum declaration.
    writer = benchlog.LogWriter("modes").set_enum("mode", ["slow", "fast"])
    writer.add_planner("p").add_run({"mode": benchlog.EnumIndex(1)})
    writer.add_planner("q").add_run({"mode": benchlog.EnumIndex(0)})
    mode = benchlog.parse(writer.to_string()).runs()["mode"]
    assert list(mode.cat.categories) == ["slow", "fast"] and mode.tolist() == ["fast", "slow"]
    assert str(benchlog.read(OMPL_LOG).runs()["status"].dtype) == "category"
    # An ENUM experiment property: a Categorical column of experiment_table(), its description in properties.
    writer.set_property("speed", benchlog.EnumIndex(0)).set_enum("speed", ["low", "high"])
    log = benchlog.parse(writer.to_string())
    assert log.experiment_table()["speed"].tolist() == ["low"] and str(log.experiment_table()["speed"].dtype) == "category"
    assert log.experiments[0].properties["speed"] == "low"


def test_runs_join_progress_on_their_keys():
    log = benchlog.parse(small_log().to_string())
    runs, progress = log.runs(), log.progress()
    keys = ["experimentid", "experiment", "planner", "run"]
    assert list(runs.columns[:4]) == keys and list(progress.columns[:4]) == keys
    assert list(log.planners().columns[:3]) == keys[:3] and log.experiment_table().columns[0] == "id"
    assert runs["run"].tolist() == [0, 1, 2, 0] and set(runs["experimentid"]) == {1}
    joined = progress.merge(runs, on=keys, how="left", validate="many_to_one", suffixes=("", "_run"))
    assert len(joined) == len(progress) == 4 and joined["time_run"].tolist() == [0.5, 0.5, 1.0, 0.25]


def test_every_progress_row_joins_one_run():
    joined = 0
    for path in VALID + CORPUS:
        try:
            log = benchlog.read(path)
        except benchlog.InvalidLogError:
            continue
        runs, progress = log.runs(), log.progress()
        keys = ["experimentid", "experiment", "planner", "run"]
        assert not runs.duplicated(keys).any(), path
        both = progress.merge(runs[keys], on=keys, how="left", validate="many_to_one", indicator=True)
        assert (both["_merge"] == "both").all(), path
        joined += len(progress) > 0
    assert joined >= 10


class PathObject:
    def __init__(self, path):
        self.path = path

    def __fspath__(self):
        return str(self.path)


def test_read_takes_paths_and_parse_takes_content(tmp):
    for path in (str(OMPL_LOG), OMPL_LOG, PathObject(OMPL_LOG)):
        assert benchlog.read(path).report.runs == 2
    with pytest.raises(TypeError, match=r"benchlog\.parse"):
        benchlog.read(OMPL_LOG.read_bytes())
    with pytest.raises(TypeError, match=r"benchlog\.parse"):
        benchlog.read(bytes(OMPL_LOG))   # a bytes path too: bytes were content before
    content = OMPL_LOG.read_bytes()
    for data, name in ((content, "<bytes>"), (bytearray(content), "<bytes>"), (content.decode(), "<str>")):
        log = benchlog.parse(data)
        assert log.file == name and log.runs().equals(benchlog.read(OMPL_LOG).runs())
    with pytest.raises(TypeError, match=r"benchlog\.read"):
        benchlog.parse(OMPL_LOG)
    with pytest.raises(benchlog.InvalidLogError, match=r"use benchlog\.read\(\)"):
        benchlog.parse(str(OMPL_LOG))   # a path given as content: said so
    with pytest.raises(benchlog.InvalidLogError) as caught:
        benchlog.parse(b"Experiment x\n")
    assert caught.value.diagnostics[0].file == "<bytes>"


@pytest.mark.parametrize("module, package", [("pandas", "python3-pandas"), ("numpy", "python3-numpy")])
def test_a_missing_pandas_or_numpy_names_the_interpreter(module, package):
    script = (
        f"import sys; sys.modules[{module!r}] = None\n"
        "import benchlog\n"
        f"log = benchlog.read({str(OMPL_LOG)!r})\n"
        "assert log.to_dict()['experiment'] == 'motion_benchmaker'\n"
        "try:\n    log.runs()\nexcept ImportError as e:\n    print(e)\n"
    )
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    assert f"need {module}" in r.stdout and package in r.stdout and sys.executable in r.stdout, r.stdout
