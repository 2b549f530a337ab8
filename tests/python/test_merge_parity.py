"""`benchlog merge` and benchlog.merge() are one library call (storage::merge_into): the
same file mode, the same summary, the same clean-up after an interrupt (issue 23).

The interrupts are deterministic: standard input is the third log, so the merge waits
on it after two logs (commit_every 1: each committed) until the test has sent SIGINT."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

import benchlog
from conftest import BENCHLOG, CORPUS, SOURCE_DIR, VALID, cli

LOGS = VALID[:2]        # merged and committed before the interrupt
STDIN_LOG = VALID[2]    # the log on standard input, sent after the signal
AFTER = VALID[3:5]      # never merged


def committed(database):
    with sqlite3.connect(database, timeout=30) as db:
        return db.execute("SELECT COUNT(*) FROM benchlog_logs").fetchone()[0]


def wait_for_logs(database, count, process):
    """Until `count` logs are committed in `database` (a path, or a function that lists the
    candidates: the temporary database of --replace); the merge then waits on stdin."""
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        assert process.poll() is None, process.communicate()
        for path in database() if callable(database) else [database]:
            try:
                if os.path.exists(path) and committed(path) >= count:
                    return
            except sqlite3.OperationalError:
                pass   # the schema is not there yet
        time.sleep(0.05)
    raise AssertionError(f"{database}: {count} logs not committed in 60 s")


def leftovers(folder, keep):
    return sorted(p.name for p in folder.iterdir() if p.name not in keep)


def with_umask(mask, fn):
    old = os.umask(mask)
    try:
        return fn()
    finally:
        os.umask(old)


@pytest.mark.parametrize("existing_mode", [None, 0o604])
@pytest.mark.parametrize("replace", [False, True])
def test_same_file_mode(tmp, existing_mode, replace):
    """A new database: 0666 less the umask; a replaced one keeps its mode (CLI and Python)."""
    modes = {}
    for who in ("cli", "python"):
        database = tmp / f"{who}.db"
        if existing_mode is not None:
            benchlog.merge(database, VALID[:1])
            os.chmod(database, existing_mode)
        if who == "cli":
            flags = ["--replace"] if replace else []
            with_umask(0o027, lambda: cli("merge", "-q", *flags, "-d", database, *LOGS))
        else:
            with_umask(0o027, lambda: benchlog.merge(database, LOGS, replace=replace))
        modes[who] = os.stat(database).st_mode & 0o7777
    expected = existing_mode if existing_mode is not None else 0o640
    assert modes == {"cli": expected, "python": expected}
    assert leftovers(tmp, {"cli.db", "python.db"}) == []


def test_same_summary(tmp):
    logs = VALID[:6] + [SOURCE_DIR / "fixtures" / "invalid" / "garbage.log"] + CORPUS[:3]
    benchlog.merge(tmp / "python.db", VALID[:2])
    cli("merge", "-q", "-d", tmp / "cli.db", *VALID[:2])
    summary = benchlog.merge(tmp / "python.db", logs)
    r = cli("merge", "-d", tmp / "cli.db", *logs, check=False)
    assert r.returncode == 1   # garbage.log is rejected
    line = r.stdout.decode().strip().splitlines()[-1]
    expected = (f"{tmp / 'cli.db'}: {summary.merged} logs merged ({summary.runs} runs), "
                f"{summary.skipped} skipped (already merged), {summary.rejected} rejected")
    assert line == expected
    assert (summary.skipped, summary.rejected) == (2, 1)


def test_a_database_input_merges_like_the_cli(tmp):
    source = tmp / "source.db"
    benchlog.merge(source, VALID[:3])
    summary = benchlog.merge(tmp / "python.db", [VALID[4], source])
    r = cli("merge", "-d", tmp / "cli.db", VALID[4], source)
    assert f"database {source} merged" in r.stdout.decode()
    assert [l.outcome for l in summary.logs] == ["merged", "merged"]
    with sqlite3.connect(tmp / "python.db") as a, sqlite3.connect(tmp / "cli.db") as b:
        count = "SELECT COUNT(*) FROM runs"
        assert a.execute(count).fetchone() == b.execute(count).fetchone()


def interrupted_merge(who, database, replace):
    """`benchlog merge` or a Python process calling merge(), LOGS then stdin then AFTER."""
    inputs = [*map(str, LOGS), "-", *map(str, AFTER)]
    if who == "cli":
        flags = ["--replace"] if replace else []
        command = [BENCHLOG, "merge", "--commit-every", "1", "-j", "1", *flags, "-d", str(database), *inputs]
    else:
        code = ("import sys, benchlog\n"
                f"benchlog.merge({str(database)!r}, sys.argv[1:], replace={replace}, commit_every=1, jobs=1)\n")
        command = [sys.executable, "-c", code, *inputs]
    return subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)


@pytest.mark.parametrize("who", ["cli", "python"])
def test_sigint_commits_the_whole_logs(tmp, who):
    database = tmp / "results.db"
    p = interrupted_merge(who, database, False)
    wait_for_logs(database, len(LOGS), p)
    p.send_signal(signal.SIGINT)
    time.sleep(0.2)
    out, err = p.communicate(STDIN_LOG.read_bytes(), timeout=60)
    if who == "cli":
        assert p.returncode == 130, err
        assert f"interrupted: {len(LOGS)} of {len(LOGS) + 1 + len(AFTER)} logs committed, the rest not merged" in err.decode()
    else:
        assert p.returncode != 0 and b"KeyboardInterrupt" in err, err
    assert committed(database) == len(LOGS)
    assert leftovers(tmp, {"results.db"}) == []


@pytest.mark.parametrize("who", ["cli", "python"])
def test_sigint_with_replace_leaves_the_target(tmp, who):
    database = tmp / "results.db"
    benchlog.merge(database, VALID[5:6])
    before = database.read_bytes()
    p = interrupted_merge(who, database, True)
    # The new database beside the target holds the first logs.
    wait_for_logs(lambda: [f for f in tmp.iterdir() if f.name.startswith(".results.db.benchlog-") and not f.name.endswith("-journal")], len(LOGS), p)
    p.send_signal(signal.SIGINT)
    time.sleep(0.2)
    out, err = p.communicate(STDIN_LOG.read_bytes(), timeout=60)
    if who == "cli":
        assert p.returncode == 130, err
        assert b"interrupted: nothing merged, " in err
    else:
        assert p.returncode != 0 and b"KeyboardInterrupt" in err, err
    assert database.read_bytes() == before
    assert leftovers(tmp, {"results.db"}) == []


@pytest.mark.parametrize("replace", [False, True])
def test_keyboard_interrupt_from_the_progress_callback(tmp, replace):
    database = tmp / "results.db"
    benchlog.merge(database, VALID[5:6])
    before = database.read_bytes()

    def progress(log, done, size):
        if log >= len(LOGS):
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        benchlog._benchlog._merge(database, [*LOGS, STDIN_LOG, *AFTER], replace, False, 1, 1, progress)
    if replace:
        assert database.read_bytes() == before
    else:
        assert committed(database) == 1 + len(LOGS)
    assert leftovers(tmp, {"results.db"}) == []


def test_mysql_target_checked_before_merging(tmp):
    database = tmp / "results.db"
    r = cli("merge", "-d", database, "--mysql", "/nonexistent/my.sql", *LOGS, check=False)
    assert r.returncode == 3
    assert b"cannot create a file in /nonexistent" in r.stderr and b"nothing merged" in r.stderr
    assert not database.exists() or committed(database) == 0


def test_a_directory_is_its_sorted_logs(tmp):
    folder = tmp / "logs"
    folder.mkdir()
    for i, log in enumerate(reversed(LOGS)):
        (folder / f"{i}.log").write_bytes(log.read_bytes())
    (folder / "notes.txt").write_text("not a log")
    r = cli("merge", "-d", tmp / "results.db", folder)
    assert f"{folder}: 2 logs".encode() in r.stderr
    with sqlite3.connect(tmp / "results.db") as db:
        files = [f for (f,) in db.execute("SELECT file FROM benchlog_logs ORDER BY rowid")]
    assert files == [str(folder / "0.log"), str(folder / "1.log")]


# convert: the same library call (benchlog::convert) behind `benchlog convert` and convert().
CONVERSIONS = [("json", None, None), ("jsonl", None, None), ("csv", "runs", None), ("csv", "progress", "overflow"), ("log", None, None)]


@pytest.mark.parametrize("to,table,nonfinite", CONVERSIONS)
def test_convert_gives_the_cli_bytes(to, table, nonfinite):
    for log in VALID[:4]:
        flags = ["--to", to] + (["--table", table] if table else []) + (["--nonfinite", nonfinite] if nonfinite else [])
        expected = cli("convert", log, *flags).stdout.decode("utf-8", "surrogateescape")
        assert benchlog.convert(log, to=to, table=table or "runs", nonfinite=nonfinite) == expected, log


@pytest.mark.parametrize("existing_mode", [None, 0o604])
def test_convert_output_has_the_cli_file_mode(tmp, existing_mode):
    modes = {}
    for who in ("cli", "python"):
        target = tmp / f"{who}.csv"
        if existing_mode is not None:
            target.write_text("old")
            os.chmod(target, existing_mode)
        if who == "cli":
            with_umask(0o027, lambda: cli("convert", VALID[0], "--to", "csv", "-o", target))
        else:
            with_umask(0o027, lambda: benchlog.convert(VALID[0], to="csv", output=target))
        modes[who] = os.stat(target).st_mode & 0o7777
    assert modes == {"cli": existing_mode or 0o640, "python": existing_mode or 0o640}
    assert (tmp / "cli.csv").read_bytes() == (tmp / "python.csv").read_bytes()
    assert leftovers(tmp, {"cli.csv", "python.csv"}) == []
