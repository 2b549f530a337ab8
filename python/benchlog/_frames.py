"""pandas DataFrames from the typed columns of benchlog._benchlog (pandas and NumPy are imported here only)."""

import sys


def _missing(module: str, package: str) -> str:
    # The module was built for one interpreter; the user may run another (pyenv, a venv).
    return (f"benchlog's DataFrame methods need {module}, which this interpreter ({sys.executable}, "
            f"Python {sys.version.split()[0]}) cannot import. Debian's /usr/bin/python3: apt install {package}; "
            f"this interpreter: {sys.executable} -m pip install {module}. Log.to_dict() works without it")


def _modules():
    # NumPy first: the compiled tables are NumPy arrays, made before pandas is used.
    try:
        import numpy  # noqa: PLC0415 (optional)
    except ImportError as e:
        raise ImportError(_missing("numpy", "python3-numpy")) from e
    try:
        import pandas  # noqa: PLC0415 (optional)
    except ImportError as e:
        raise ImportError(_missing("pandas", "python3-pandas")) from e
    return pandas, numpy


def _categorical(pd, np, values, mask, labels):
    """An ENUM column: a Categorical of the enum's descriptions. A description the enum
    repeats (OMPL's status has "Unknown status" for 0, 8 and 9) is one category; an index
    past the enum (a warning of the validator) leaves the column Int64."""
    if len(values) and (values[~mask].min(initial=0) < 0 or values[~mask].max(initial=0) >= len(labels)):
        return pd.Series(pd.arrays.IntegerArray(values, mask))
    categories = list(dict.fromkeys(labels))
    first = np.array([categories.index(label) for label in labels] + [-1], dtype=np.int64)
    return pd.Series(pd.Categorical.from_codes(first[np.where(mask, -1, values)], categories=categories))


def frame(core, table: str):
    """The DataFrame of one table of a parsed log: float64, Int64, boolean, category or object columns."""
    pd, np = _modules()
    data = {}
    for name, kind, values, mask, labels in core.table(table):
        if kind == "real":
            data[name] = pd.Series(values, dtype="float64", copy=False)
        elif kind == "integer":
            data[name] = pd.Series(pd.arrays.IntegerArray(values, mask))
        elif kind == "enum":
            data[name] = _categorical(pd, np, values, mask, labels)
        elif kind == "boolean":
            data[name] = pd.Series(pd.arrays.BooleanArray(values, mask))
        else:
            array = np.empty(len(values), dtype=object)
            array[:] = values
            data[name] = pd.Series(array, dtype=object, copy=False)
    return pd.DataFrame(data, copy=False) if data else pd.DataFrame()
