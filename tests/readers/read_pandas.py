"""pandas' side of the reader suite: read_csv and read_json(lines=True) with
default options; each column as (name, dtype, values) with the values as Python
objects (None for missing, floats with NaN and infinities as they are)."""
import math
import warnings

import pandas


def _value(v):
    if v is None or v is pandas.NaT:
        return None
    if isinstance(v, pandas.Timestamp):
        return ("date", v.strftime("%Y-%m-%d %H:%M:%S"))
    if hasattr(v, "item"):  # numpy scalars
        v = v.item()
    return v


def read(path, fmt, default=False):
    """JSON Lines with dtype=False (read_json makes a float column whose values
    are all whole numbers int64); default=True: read_json with no options.
    (precise_float=True would give exact doubles, but refuses 1e999.)"""
    with warnings.catch_warnings():
        # DtypeWarning (mixed types in one column) would be a failure the
        # comparison reports by value; the warning itself is noise here.
        warnings.simplefilter("ignore")
        if fmt == "csv":
            frame = pandas.read_csv(path)
        elif default:
            frame = pandas.read_json(path, lines=True)
        else:
            frame = pandas.read_json(path, lines=True, dtype=False)
    columns = []
    for name in frame.columns:
        series = frame[name]
        values = [_value(v) for v in series.tolist()]
        if str(series.dtype) == "object":
            # object columns hold NaN (a float) for an empty field.
            values = [None if isinstance(v, float) and math.isnan(v) else v for v in values]
        columns.append((str(name), str(series.dtype), values))
    return columns


def version():
    return pandas.__version__
