"""benchlog: read, validate, write and merge OMPL benchmark logs from Python.

A thin layer over benchlog's C++ libraries (the same parser, validator, writer,
storage and converters as the `benchlog` command):

    import benchlog
    log = benchlog.read("maze.log")            # InvalidLogError if the log has an error
    runs = log.runs()                           # pandas DataFrame, the columns of spec/csv.md
    runs.groupby("planner")["time"].median()
    benchlog.validate("broken.log").errors      # Diagnostic objects, as `benchlog validate --format json`
    benchlog.merge("results.db", ["maze.log"])  # as `benchlog merge -d results.db maze.log`

A file that cannot be opened raises what open() raises (FileNotFoundError,
PermissionError, IsADirectoryError: OSError with errno and filename);
InvalidLogError is for what a file contains. pandas and NumPy are needed by the
DataFrame methods only. Calls that parse, merge or convert release the GIL, so
threads run them in parallel.
"""

import errno as _errno
import json as _json
import os as _os

from . import _benchlog
from ._benchlog import (
    Diagnostic,
    EnumIndex,
    LogResult,
    LogWriter,
    MergeSummary,
    Planner,
    PlannerStatus,
    PropertyType,
    RealFormat,
    Report,
    Run,
)
from ._frames import frame as _frame

__version__: str = _benchlog.__version__

__all__ = [
    "Diagnostic", "EnumIndex", "Error", "DatabaseError", "InvalidLogError", "Experiment", "Log", "LogResult",
    "LogWriter", "MergeSummary", "Planner", "PlannerStatus", "PropertyType", "RealFormat", "Report", "Run",
    "convert", "merge", "parse", "read", "validate", "__version__",
]

# The first bytes of every SQLite database file (https://www.sqlite.org/fileformat.html).
_SQLITE_HEADER = b"SQLite format 3\x00"


class Error(Exception):
    """Base class of benchlog's exceptions."""


class InvalidLogError(Error, ValueError):
    """A log (or JSON document) has an error; .diagnostics lists them (Diagnostic objects)."""

    def __init__(self, message: str, diagnostics=(), summary: "MergeSummary | None" = None):
        super().__init__(message)
        self.diagnostics: list[Diagnostic] = list(diagnostics)
        self.summary = summary


class DatabaseError(Error, OSError):
    """The database failed (I/O, lock timeout, corruption, a layout to migrate first).

    .summary holds what merge() did before it stopped (the log in flight was rolled back).
    """

    def __init__(self, message: str, summary: "MergeSummary | None" = None):
        super().__init__(message)
        self.summary = summary


class Experiment:
    """The header of a log: name, properties (dict, typed by their declared type, an ENUM by its description),
    planners (list of dicts: name, parameters, run_properties, progress_properties, runs).

    A planner's parameters are typed by their text, which a log does not declare:
    "true"/"false" bool, an integer int, a decimal (or nan, inf) float, else str
    ({"range": 0.282843, "max_nearest_neighbors": 8, "name": "rrt"})."""

    def __init__(self, header: dict):
        self.name: str = header["name"]
        self.properties: dict = header["properties"]
        self.planners: list[dict] = header["planners"]
        self.dialect: str = header["dialect"]

    def __repr__(self) -> str:
        return f"<benchlog.Experiment {self.name!r}: {_plural(len(self.planners), 'planner')}>"


class Log:
    """A valid log, parsed once (benchlog.read() or benchlog.parse()). Tables come as
    pandas DataFrames with the columns of the CSV tables (spec/csv.md), typed by the
    declared type: REAL float64 (nan and inf kept, a missing value is NaN), INTEGER
    nullable Int64, ENUM (status) a Categorical of the enum's descriptions in the log,
    BOOLEAN nullable boolean, text object (None when missing).

    Every table starts with the keys of spec/csv.md: experimentid (1, the log's
    experiment; id in experiment_table()), experiment, planner and, in runs() and
    progress(), run: join runs() and progress() on these four."""

    def __init__(self, core, report: Report):
        self._core = core
        self.report: Report = report
        self.file: str = report.file
        self.experiments: list[Experiment] = [Experiment(core.experiment())]

    def runs(self):
        """One row per run: experimentid, experiment, planner, run (the index of the run
        within its planner, as progress()'s run), then a column per run property
        (`solution length` -> `solution_length`), as `benchlog convert --to csv`."""
        return _frame(self._core, "runs")

    def progress(self):
        """One row per progress sample: experimentid, experiment, planner, run (index of
        the run within its planner), time, then the other progress properties."""
        return _frame(self._core, "progress")

    def planners(self):
        """One row per planner block: experimentid, experiment, planner, then its parameters, each
        column typed by its values as Experiment.planners' parameters are."""
        return _frame(self._core, "planners")

    def experiment_table(self):
        """One row per experiment: id, name, totaltime, timelimit, memorylimit, runcount,
        version, hostname, cpuinfo, date, seed, setup, then the experiment properties."""
        return _frame(self._core, "experiments")

    def to_dict(self) -> dict:
        """The JSON document of spec/json.md as Python objects (no pandas needed)."""
        return _json.loads(self._core.to_json())

    def __repr__(self) -> str:
        (experiment,) = self.experiments
        return (f"<benchlog.Log {self.file}: experiment {experiment.name!r} ({self.report.dialect}), "
                f"{_plural(self.report.planners, 'planner')}, {_plural(self.report.runs, 'run')}>")


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def _first_error(diagnostics) -> str:
    for d in diagnostics:
        if d.severity == "error":
            return str(d)
    return str(diagnostics[0]) if diagnostics else "invalid log"


def _is_content(value) -> bool:
    return isinstance(value, (bytes, bytearray, memoryview))


def _open_input(path) -> bytes:
    """Opens the input as open() does, so that a file that cannot be read raises
    FileNotFoundError, PermissionError or IsADirectoryError (errno and filename set)
    before the library reads it; returns its first bytes. "-" is standard input."""
    if path in ("-", b"-"):
        return b""
    with open(path, "rb") as f:
        try:
            return f.read(len(_SQLITE_HEADER))
        except OSError as e:   # read() names no file: say which
            raise OSError(e.errno, e.strerror, path) from None


def _refuse_database(name, head: bytes) -> None:
    if head.startswith(_SQLITE_HEADER):
        shown = _os.fsdecode(name)
        raise InvalidLogError(f"{shown}: an SQLite database, not a log: read its tables with sqlite3 "
                              f"(pandas.read_sql), or see what it holds with `benchlog info {shown}`")


def _refuse_unreadable(errors) -> None:
    for d in errors:
        if d.code == "E001":   # opened, then not readable (an I/O error, a size limit): not its content
            raise OSError(_errno.EIO, d.message, d.file)


def _log(core, report: Report, content=None) -> Log:
    if core is not None:
        return Log(core, report)
    _refuse_unreadable(report.errors)
    message = _first_error(report.diagnostics)
    if isinstance(content, str) and "\n" not in content and _os.path.exists(content):
        message += f" (parse() takes a log's content; to read the file {content!r} use benchlog.read())"
    raise InvalidLogError(message, report.diagnostics)


def read(path) -> Log:
    """Parse and validate the log at `path` (str or os.PathLike) and return it as a Log.

    A file that cannot be opened raises what open() raises: FileNotFoundError,
    PermissionError, IsADirectoryError (OSError, with errno and filename).
    InvalidLogError (with .diagnostics, the validator's) if the log has an error,
    or if the file is an SQLite database or binary data, not a log; warnings do not
    stop it (they are in log.report). bytes are refused (TypeError): a log's
    content goes to benchlog.parse().

        >>> log = benchlog.read("maze.log")
        >>> log.runs().groupby("planner")["time"].median()
    """
    if _is_content(path):
        raise TypeError(f"read() takes a path (str or os.PathLike), not {type(path).__name__}: "
                        "for a log's content use benchlog.parse(data)")
    path = _os.fspath(path)
    _refuse_database(path, _open_input(path))
    return _log(*_benchlog._read(path))


def parse(data) -> Log:
    """Parse and validate a log's content (bytes, or str) and return it as a Log.

    Diagnostics name the file <bytes> (or <str>). InvalidLogError as read();
    TypeError for anything else (a path goes to benchlog.read()).

        >>> log = benchlog.parse(subprocess.run(cmd, capture_output=True).stdout)
    """
    if isinstance(data, str):
        content, name = data.encode("utf-8", "surrogateescape"), "<str>"
    elif _is_content(data):
        content, name = data, "<bytes>"
    else:
        raise TypeError(f"parse() takes a log's content (bytes or str), not {type(data).__name__}: "
                        "for a path use benchlog.read(path)")
    _refuse_database(name, bytes(content[:len(_SQLITE_HEADER)]))
    core, report = _benchlog._read(content, name)
    return _log(core, report, data)


def validate(path, dialect: "str | None" = None, strict: bool = False) -> Report:
    """Check a log against the format (spec/format.md) and report every problem.

    path: the log's path (str or os.PathLike), or its content as bytes.
    dialect: skip detection ("ompl", "moveit-legacy-setup", "moveit-legacy",
    "moveit-legacy-start", "moveit", "moveit2", "robowflex",
    "moveit-benchmark-suite"); ValueError for another name.
    strict: warnings count as errors.

    A file that cannot be opened raises what open() raises (FileNotFoundError,
    PermissionError, IsADirectoryError), one that cannot be read an OSError (EIO).
    Never raises for what a file contains:
    the Report says what is wrong (report.errors, report.warnings: lists of
    Diagnostic), with the same diagnostics in the same order as
    `benchlog validate --format json`.

        >>> r = benchlog.validate("broken.log")
        >>> r.valid, [str(d) for d in r.errors][:1]
        (False, ['broken.log:12:1: error: ... [E206]'])
    """
    if not _is_content(path):
        path = _os.fspath(path)
        _open_input(path)
    report = _benchlog._validate(path, dialect, strict)
    _refuse_unreadable(report.errors)
    return report


def merge(database, paths, replace: bool = False,
          allow_duplicates: bool = False, jobs: int = 0, commit_every: int = 256) -> MergeSummary:
    """Merge logs into the SQLite database of ompl_benchmark_statistics (or a
    PostgreSQL database: "postgresql://..." or "pg:..."), as `benchlog merge -d DATABASE PATHS`.

    The guarantees are the command's (same code): each log all of it or nothing
    (a savepoint in a transaction that commits after commit_every logs or a
    second, as --commit-every; a crash loses the logs since the last commit), idempotent (a log already merged, by SHA-256, is
    skipped unless allow_duplicates), concurrent writers wait for each other.
    An invalid log is rejected (summary.rejected, its LogResult has the
    diagnostics) and the others still merge. replace=True builds a new database
    beside DATABASE and renames it into place only if every log merged
    (otherwise InvalidLogError, DATABASE left as it was). A database failure
    raises DatabaseError (with .summary). jobs: parser threads (0: one per core).
    Every path is opened first: one that cannot be raises FileNotFoundError,
    PermissionError or IsADirectoryError and nothing is merged.

        >>> s = benchlog.merge("results.db", ["maze.log", "toy.log"])
        >>> s.merged, s.runs
    """
    if isinstance(paths, (str, bytes, _os.PathLike)):
        paths = [paths]
    paths = [_os.fspath(p) for p in paths]
    for p in paths:
        _open_input(p)
    summary, refused = _benchlog._merge(database, list(paths), replace, allow_duplicates, jobs, commit_every)
    if refused:
        raise DatabaseError(refused, summary)
    if summary.database_failed:
        raise DatabaseError(f"{summary.database}: {summary.database_error}", summary)
    if replace and not summary.replaced:
        rejected = [d for r in summary.logs if r.outcome == "rejected" for d in r.diagnostics]
        raise InvalidLogError(f"{summary.database} left as it was (replace=True needs every log to merge)", rejected, summary)
    return summary


def convert(path, to: str = "json", table: str = "runs", output=None,
            nonfinite: "str | None" = None) -> "str | None":
    """Convert a log (or its JSON document) as `benchlog convert PATH --to TO [--table TABLE] [-o OUTPUT] [--nonfinite F]`.

    to: "json" (spec/json.md), "jsonl" (one object per run), "csv" (spec/csv.md;
    table: "runs", "progress", "experiments" or "planners") or "log" (OMPL's layout).
    nonfinite (csv, jsonl): how NaN and infinity are spelled, "name", "overflow" or "null"
    (default: the command's, name for csv and null for jsonl; spec/csv.md says which reader needs which).
    Returns the text when output is None; otherwise writes OUTPUT whole or not at
    all and returns None. InvalidLogError (with .diagnostics) for an invalid input;
    FileNotFoundError, PermissionError, IsADirectoryError (OSError) for a PATH that
    cannot be opened or an OUTPUT that cannot be written.
    """
    path = _os.fspath(path)
    _refuse_database(path, _open_input(path))
    result = _benchlog._convert(path, to, table, output, nonfinite)
    if isinstance(result, list):
        _refuse_unreadable(result)
        raise InvalidLogError(_first_error(result), result)
    return result
