"""benchlog: read, validate, write and merge OMPL benchmark logs from Python.

A thin layer over benchlog's C++ libraries (the same parser, validator, writer,
storage and converters as the `benchlog` command):

    import benchlog
    log = benchlog.read("maze.log")            # InvalidLogError if the log has an error
    runs = log.runs()                           # pandas DataFrame, the columns of spec/csv.md
    runs.groupby("planner")["time"].median()
    benchlog.validate("broken.log").diagnostics # as `benchlog validate --format json`
    benchlog.merge("results.db", ["maze.log"])  # as `benchlog merge -d results.db maze.log`

pandas is needed by the DataFrame methods only. Calls that parse, merge or
convert release the GIL, so threads run them in parallel.
"""

import json as _json
import os as _os
from typing import Any, Dict, List, Optional, Sequence, Union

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
    validate,
)
from ._frames import frame as _frame

__version__: str = _benchlog.__version__

__all__ = [
    "Diagnostic", "EnumIndex", "Error", "DatabaseError", "InvalidLogError", "Experiment", "Log", "LogResult",
    "LogWriter", "MergeSummary", "Planner", "PlannerStatus", "PropertyType", "RealFormat", "Report", "Run",
    "convert", "merge", "read", "validate", "__version__",
]

PathLike = Union[str, "_os.PathLike[str]"]


class Error(Exception):
    """Base class of benchlog's exceptions."""


class InvalidLogError(Error, ValueError):
    """A log (or JSON document) has an error; .diagnostics lists them (Diagnostic objects)."""

    def __init__(self, message: str, diagnostics: Sequence[Diagnostic] = (), summary: Optional[MergeSummary] = None):
        super().__init__(message)
        self.diagnostics: List[Diagnostic] = list(diagnostics)
        self.summary = summary


class DatabaseError(Error, OSError):
    """The database failed (I/O, lock timeout, corruption, a layout to migrate first).

    .summary holds what merge() did before it stopped (the log in flight was rolled back).
    """

    def __init__(self, message: str, summary: Optional[MergeSummary] = None):
        super().__init__(message)
        self.summary = summary


class Experiment:
    """The header of a log: name, properties (dict, typed by their declared type),
    planners (list of dicts: name, parameters, run_properties, progress_properties, runs)."""

    def __init__(self, header: Dict[str, Any]):
        self.name: str = header["name"]
        self.properties: Dict[str, Any] = header["properties"]
        self.planners: List[Dict[str, Any]] = header["planners"]
        self.dialect: str = header["dialect"]

    def __repr__(self) -> str:
        return f"<benchlog.Experiment {self.name!r}: {len(self.planners)} planners>"


class Log:
    """A valid log, parsed once (benchlog.read()). Tables come as pandas DataFrames
    with the columns of the CSV tables (spec/csv.md), typed by the declared type:
    REAL float64 (nan and inf kept, a missing value is NaN), INTEGER and ENUM
    nullable Int64, BOOLEAN nullable boolean, text object (None when missing)."""

    def __init__(self, core: Any, report: Report):
        self._core = core
        self.report: Report = report
        self.file: str = report.file
        self.experiments: List[Experiment] = [Experiment(core.experiment())]

    def runs(self) -> Any:
        """One row per run: experiment, planner, then a column per run property
        (`solution length` -> `solution_length`), as `benchlog convert --to csv`."""
        return _frame(self._core.table("runs"))

    def progress(self) -> Any:
        """One row per progress sample: experiment, planner, run (index of the run
        within its planner), time, then the other progress properties."""
        return _frame(self._core.table("progress"))

    def planners(self) -> Any:
        """One row per planner block: experiment, planner, then its parameters (text)."""
        return _frame(self._core.table("planners"))

    def experiment_table(self) -> Any:
        """One row per experiment: name, totaltime, timelimit, memorylimit, runcount,
        version, hostname, cpuinfo, date, seed, setup, then the experiment properties."""
        return _frame(self._core.table("experiments"))

    def to_dict(self) -> Dict[str, Any]:
        """The JSON document of spec/json.md as Python objects (no pandas needed)."""
        return _json.loads(self._core.to_json())

    def __repr__(self) -> str:
        return f"<benchlog.Log {self.file}: {self.report.dialect}, {self.report.planners} planners, {self.report.runs} runs>"


def _first_error(diagnostics: Sequence[Diagnostic]) -> str:
    for d in diagnostics:
        if d.severity == "error":
            return str(d)
    return str(diagnostics[0]) if diagnostics else "invalid log"


def read(path: Union[PathLike, bytes]) -> Log:
    """Parse and validate a log (its path, or its content as bytes) and return it as a Log.

    Raises InvalidLogError (with .diagnostics, the validator's) if the log has an error;
    warnings do not stop it (they are in log.report.diagnostics).

        >>> log = benchlog.read("maze.log")
        >>> log.runs().groupby("planner")["time"].median()
    """
    core, report = _benchlog._read(path)
    if core is None:
        raise InvalidLogError(_first_error(report.diagnostics), report.diagnostics)
    return Log(core, report)


def merge(database: PathLike, paths: Sequence[PathLike], replace: bool = False,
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

        >>> s = benchlog.merge("results.db", ["maze.log", "toy.log"])
        >>> s.merged, s.runs
    """
    if isinstance(paths, (str, bytes, _os.PathLike)):
        paths = [paths]
    summary, refused = _benchlog._merge(database, list(paths), replace, allow_duplicates, jobs, commit_every)
    if refused:
        raise DatabaseError(refused, summary)
    if summary.database_failed:
        raise DatabaseError(f"{summary.database}: {summary.database_error}", summary)
    if replace and not summary.replaced:
        rejected = [d for r in summary.logs if r.outcome == "rejected" for d in r.diagnostics]
        raise InvalidLogError(f"{summary.database} left as it was (replace=True needs every log to merge)", rejected, summary)
    return summary


def convert(path: PathLike, to: str = "json", table: str = "runs", output: Optional[PathLike] = None,
            nonfinite: Optional[str] = None) -> Optional[str]:
    """Convert a log (or its JSON document) as `benchlog convert PATH --to TO [--table TABLE] [-o OUTPUT] [--nonfinite F]`.

    to: "json" (spec/json.md), "jsonl" (one object per run), "csv" (spec/csv.md;
    table: "runs", "progress", "experiments" or "planners") or "log" (OMPL's layout).
    nonfinite (csv, jsonl): how NaN and infinity are spelled, "name", "overflow" or "null"
    (default: the command's, name for csv and null for jsonl; spec/csv.md says which reader needs which).
    Returns the text when output is None; otherwise writes OUTPUT whole or not at
    all and returns None. InvalidLogError (with .diagnostics) for an invalid input.
    """
    result = _benchlog._convert(path, to, table, output, nonfinite)
    if isinstance(result, list):
        raise InvalidLogError(_first_error(result), result)
    return result
