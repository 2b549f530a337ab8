"""pandas DataFrames from the typed columns of benchlog._benchlog (pandas is imported here only)."""

from typing import Any, List, Tuple


def _pandas() -> Any:
    try:
        import pandas  # noqa: PLC0415 (pandas is optional)
    except ImportError as e:
        raise ImportError(
            "benchlog's DataFrame methods need pandas (Debian: apt install python3-pandas; "
            "pip: pip install pandas); Log.to_dict() works without it"
        ) from e
    return pandas


def frame(columns: List[Tuple[str, str, Any, Any]]) -> Any:
    """A DataFrame from [(name, kind, values, mask)]: float64, Int64, boolean or object columns."""
    pd = _pandas()
    import numpy as np  # noqa: PLC0415 (comes with pandas)

    data = {}
    for name, kind, values, mask in columns:
        if kind == "real":
            data[name] = pd.Series(values, dtype="float64", copy=False)
        elif kind == "integer":
            data[name] = pd.Series(pd.arrays.IntegerArray(values, mask))
        elif kind == "boolean":
            data[name] = pd.Series(pd.arrays.BooleanArray(values, mask))
        else:
            array = np.empty(len(values), dtype=object)
            array[:] = values
            data[name] = pd.Series(array, dtype=object, copy=False)
    return pd.DataFrame(data, copy=False) if data else pd.DataFrame()
