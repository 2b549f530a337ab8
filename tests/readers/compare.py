"""The checks of the reader suite: what a reader loaded against the database.

Per column: the reader's type must fit the declared type (REAL a float type;
INTEGER and ENUM an integer type, or float where pandas has a missing value
and always in readr, which guesses no integers; BOOLEAN integer or boolean;
text anything that gives the values back), and every value must be the
database's: NaN, +-infinity and missing told apart wherever the reader can hold
them (pandas has one NaN for NaN and missing in a float column).
"""
import collections
import csv
import datetime
import json
import math
import re
import struct

NAN_TEXTS = ("NaN", "nan")
csv.field_size_limit(1 << 30)  # setup texts of MoveIt logs are long
# Readers whose default float parser is not correctly rounded (pandas read_csv
# without float_precision="round_trip", read_json without precise_float=True,
# readr, R's own parser): a value may come out a little off; counted and
# printed, not an error unless further off than MAX_RELATIVE (pandas' JSON
# parser keeps about 15 digits: 1.1e-12 relative measured).
INEXACT = ("pandas", "pandas-default", "read.csv", "readr")
MAX_RELATIVE = 2e-12
MAX_ABSOLUTE_PANDAS = 1e-14
# pandas' default NA strings (read_csv na_values): a text that is one of them is read as missing.
PANDAS_NA = {"", "#N/A", "#N/A N/A", "#NA", "-1.#IND", "-1.#QNAN", "-NaN", "-nan", "1.#IND", "1.#QNAN", "<NA>", "N/A", "NA", "NULL", "NaN", "None", "n/a", "nan", "null"}


def csv_text(path):
    """(header, rows) as Python's csv module reads the file (the oracle for NaN)."""
    with open(path, newline="", encoding="utf-8", errors="surrogateescape") as f:
        rows = list(csv.reader(f))
    return rows[0] if rows else [], rows[1:]


# --- reader output -----------------------------------------------------------

def _classify(reader, t):
    reader = reader.replace("-default", "")
    t = t.split("(")[0].strip()
    if reader == "pandas":
        return {"float64": "float", "int64": "int", "uint64": "int", "bool": "bool", "object": "text"}.get(t, "date" if t.startswith("datetime") else t)
    if reader == "polars":
        if t.startswith("Float"):
            return "float"
        if re.match(r"U?Int", t):
            return "int"
        return {"Bool": "bool", "String": "text", "Utf8": "text", "Null": "null", "Datetime": "date", "Date": "date"}.get(t, t)
    if reader == "duckdb":
        if t in ("DOUBLE", "FLOAT", "DECIMAL"):
            return "float"
        if t in ("BIGINT", "INTEGER", "HUGEINT", "SMALLINT", "TINYINT", "UBIGINT", "UINTEGER"):
            return "int"
        return {"BOOLEAN": "bool", "VARCHAR": "text", "DATE": "date", "TIMESTAMP": "date", "TIME": "date", '"NULL"': "null"}.get(t, t)
    return {"numeric": "float", "integer": "int", "logical": "bool", "character": "text", "POSIXct": "date", "Date": "date", "hms": "date"}.get(t, t)


def _node_value(v, cls):
    if isinstance(v, dict):
        if "f" in v:
            return float(v["f"])
        if "i" in v:
            return int(v["i"])
        return ("date", v["o"])
    if cls == "float" and isinstance(v, (int, float)) and not isinstance(v, bool):
        return float(v)
    if cls == "date" and isinstance(v, str):
        return ("date", v)
    return v


def load_node(path, results, versions):
    with open(path) as f:
        out = json.load(f)
    versions["polars (nodejs-polars)"] = out["versions"]["polars"]
    versions["duckdb (@duckdb/node-api)"] = out["versions"]["duckdb"]
    for entry in out["results"]:
        key = (entry["path"], entry["reader"])
        if "error" in entry:
            results[key] = entry["error"]
            continue
        cols = []
        for name, t, values in entry["columns"]:
            cls = _classify(entry["reader"], t)
            cols.append((name, t, [_node_value(v, cls) for v in values]))
        results[key] = cols


_UNESCAPE = re.compile(r"\\(.)")


def _r_value(v, cls):
    if v == "~":
        return None
    if v.startswith("="):
        s = _UNESCAPE.sub(lambda m: {"t": "\t", "n": "\n", "r": "\r"}.get(m.group(1), m.group(1)), v[1:])
        return ("date", s) if cls == "date" else s
    if v in ("T", "F"):
        return v == "T"
    return int(v) if cls == "int" else float(v)


def load_r(path, results, versions):
    key = None
    with open(path, encoding="utf-8", errors="surrogateescape", newline="\n") as f:
        lines = f.read().split("\n")
    col = None
    for line in lines:
        if not line:
            continue
        tag, _, rest = line.partition("\t")
        if tag == "VERSION":
            name, _, v = rest.partition("\t")
            versions[name] = v
        elif tag == "FILE":
            path_, _, reader = rest.rpartition("\t")
            key = (path_, reader)
            results[key] = []
        elif tag == "ERROR":
            results[key] = rest
        elif tag == "COL":
            name, _, cls = rest.rpartition("\t")
            col = (_r_value("=" + name, "text"), cls)
        elif tag == "VAL":
            cls = _classify("R", col[1])
            values = [_r_value(v, cls) for v in rest.split("\t")] if rest else []  # every value is a non-empty string
            results[key].append((col[0], col[1], values))


# --- checks ------------------------------------------------------------------

def _ulps(a, b):
    def key(x):
        i = struct.unpack("<q", struct.pack("<d", x))[0]
        return i if i >= 0 else -(i & 0x7FFFFFFFFFFFFFFF)
    return abs(key(a) - key(b))


def _is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _same_name(reader, got, want):
    if got == want:
        return True
    # read.csv: check.names makes syntactic names; pandas and polars rename repeats.
    syntactic = re.sub(r"[^A-Za-z0-9._]", ".", want)
    if not re.match(r"[A-Za-z.]", syntactic) or re.match(r"\.[0-9]", syntactic):
        syntactic = "X" + syntactic
    return got == syntactic or re.fullmatch(re.escape(want) + r"(\.\d+|_duplicated_\d+)", got) is not None


class report:
    def __init__(self):
        self.tally = collections.defaultdict(lambda: [0, 0])  # (reader, fmt, form, table, kind) -> [columns, failed]
        self.failures = []
        self.measured_failures = []
        self.inexact = collections.Counter()
        self.max_ulps = collections.Counter()
        self.max_relative = collections.defaultdict(float)
        self.notes = collections.Counter()

    def _fail(self, required, where, reader, message):
        (self.failures if required else self.measured_failures).append(f"{where} [{reader}]: {message}")

    def check(self, where, reader, fmt, form, table, truth, text, got, required):
        header, rows = text
        if isinstance(got, str) and not rows and fmt == "jsonl":
            self.notes[(reader, "an empty file (no runs) refused: " + got[:60])] += 1
            return
        if isinstance(got, str):
            self._fail(required, where, reader, f"cannot read: {got}")
            self.tally[(reader, fmt, form, table, "file")][1] += 1
            return
        if fmt == "csv" and len(got) != len(header):
            self._fail(required, where, reader, f"{len(got)} columns, the header has {len(header)}")
            return
        columns = self._expected(table, truth, header, rows, where, reader, required)
        if columns is None:
            return
        by_name = {name: col for name, col in columns.items()}
        for k, (name, rtype, values) in enumerate(got):
            want = header[k] if fmt == "csv" else name
            if fmt == "csv" and not _same_name(reader, name, want):
                self._fail(required, where, reader, f"column {k} is named {name!r}, the header says {want!r}")
            if want not in by_name:
                self.notes[(reader, "column without a database column")] += 1
                continue
            kind, exp = by_name[want]
            if fmt == "jsonl" and form == "null":
                exp = [None if (isinstance(e, float) and not math.isfinite(e)) else e for e in exp]
            self.tally[(reader, fmt, form, table, kind)][0] += 1
            problem = self._column(reader, kind, _classify(reader, rtype), values, exp)
            if problem:
                self.tally[(reader, fmt, form, table, kind)][1] += 1
                self._fail(required, where, reader, f"{want} ({kind}, read as {rtype}): {problem}")

    def _expected(self, table, truth, header, rows, where, reader, required):
        """{column: (kind, values)} with NaN where the database has NULL and the CSV NaN."""
        texts = {h: [r[k] for r in rows] for k, h in enumerate(header)}
        if table == "planners":
            return {h: ("untyped", [t if t != "" else None for t in col]) for h, col in texts.items()}
        if len(truth.rows) != len(rows):
            # merge keeps the first of duplicate progress samples, as the reference does.
            self.notes[f"{table}: rows not in the database (checked against the CSV)"] += 1
            kinds = dict(truth.columns)
            return {h: (kinds.get(h, "text"), [self._oracle(kinds.get(h, "text"), None, x) for x in col]) for h, col in texts.items()}
        out = {}
        for k, (name, kind) in enumerate(truth.columns):
            values = [r[k] for r in truth.rows]
            t = texts.get(name)
            if t is not None:
                values = [self._oracle(kind, v, s) for v, s in zip(values, t)]
            out[name] = (kind, values)
        return out

    def _oracle(self, kind, v, s):
        """The database's value, or the CSV's where the two differ on purpose
        (spec/csv.md: NaN and infinity are NULL in the database; merge fills in
        defaults such as memorylimit 0 for a log without the line; block texts
        in the database have LF line ends). Counted, so the summary shows them."""
        if kind == "text":
            if (v or "") == s or (v is None and s == ""):
                return v
            self.notes["CSV text differs from the database (checked against the CSV)"] += 1
            return s if s != "" else None
        if s == "":
            if v is not None:
                self.notes["CSV empty where the database has a value (checked against the CSV)"] += 1
            return None
        try:
            x = float(s)
        except ValueError:
            return v
        if v is None:
            if math.isfinite(x):
                self.notes["CSV number where the database has NULL (checked against the CSV)"] += 1
            return x if kind == "real" or not math.isfinite(x) else int(x)
        if _is_num(v) and (v == x or (math.isnan(x) and isinstance(v, float) and math.isnan(v))):
            return v
        self.notes["CSV number differs from the database (checked against the CSV)"] += 1
        return x if kind == "real" else int(x)

    def _column(self, reader, kind, cls, values, exp):
        if len(values) != len(exp):
            return f"{len(values)} values, expected {len(exp)}"
        present = [e for e in exp if e is not None]
        missing = len(present) < len(exp)
        if present:
            if kind == "real" and cls != "float":
                return f"type {cls}, not a float type"
            if kind in ("integer", "enum", "boolean"):
                ok = cls == "int" or (kind == "boolean" and cls == "bool")
                # pandas holds booleans with missing values in an object column.
                ok = ok or (kind == "boolean" and cls == "text" and reader.startswith("pandas") and missing
                            and all(isinstance(v, bool) for v in values if v is not None))
                ok = ok or (cls == "float" and (reader == "readr" or (reader.startswith("pandas") and missing)))
                # R's integers have 32 bits: read.csv makes a larger column numeric.
                ok = ok or (cls == "float" and reader == "read.csv" and any(_is_num(e) and abs(e) > 2**31 - 1 for e in present))
                if not ok:
                    return f"type {cls}, not an integer{' or boolean' if kind == 'boolean' else ''} type"
        for i, (v, e) in enumerate(zip(values, exp)):
            problem = self._value(reader, kind, cls, v, e)
            if problem:
                return f"row {i}: {problem} (expected {e!r}, got {v!r})"
        return None

    def _value(self, reader, kind, cls, v, e):
        if e is None:
            if v is None or (v == "" and reader != "pandas"):
                return None
            if reader.startswith("pandas") and isinstance(v, float) and math.isnan(v):
                return None  # pandas: one NaN for NaN and missing
            return "missing expected"
        if isinstance(e, float) and math.isnan(e):
            return None if isinstance(v, float) and math.isnan(v) else "NaN expected"
        if kind in ("text", "untyped") and isinstance(e, str):
            if e == "" and (v is None or (isinstance(v, float) and math.isnan(v))):
                self.notes[(reader, "an empty text read as missing (an empty field is missing in CSV; null in JSON Lines)")] += 1
                return None
            problem = self._text(v, e, reader)
            if problem and v is None and reader.startswith("pandas") and e in PANDAS_NA:
                self.notes[(reader, f"text {e!r} read as missing (pandas' default NA strings)")] += 1
                return None
            if problem and isinstance(v, str) and reader == "read.csv" and v == e.replace("\r\n", "\n"):
                self.notes[(reader, "CR LF inside a quoted field read as LF (as the database has it)")] += 1
                return None
            if problem and _is_num(v) and re.fullmatch(r"0[xX][0-9a-fA-F]+", e) and int(e, 16) == v:
                self.notes[(reader, f"hexadecimal text {e!r} read as the number {v}")] += 1
                return None
            if problem == "digits lost":
                self.notes[(reader, "integer text beyond 2^53 (seed) read as a double: digits lost")] += 1
                return None
            return problem
        if isinstance(v, bool) and kind == "boolean":
            v = int(v)
        if not _is_num(v):
            return "a number expected"
        return None if self._close(reader, v, e) else "another number"

    def _close(self, reader, v, e):
        if v == e:
            return True
        # pandas' JSON parser (precise_float=False) keeps about 15 decimal places.
        bound = max(MAX_RELATIVE * abs(e), MAX_ABSOLUTE_PANDAS if reader.startswith("pandas") else 0.0) if isinstance(e, float) else 0.0
        if isinstance(e, float) and math.isfinite(e) and math.isfinite(v) and reader in INEXACT and abs(v - e) <= bound:
            self.inexact[reader] += 1
            self.max_ulps[reader] = max(self.max_ulps[reader], _ulps(v, e))
            self.max_relative[reader] = max(self.max_relative[reader], abs(v - e) / abs(e))
            return True
        return False

    def _text(self, v, e, reader):
        if isinstance(v, str):
            if v == e:
                return None
            return "another text" if v.strip() != e.strip() else "the same text without its outer spaces"
        if isinstance(v, tuple):
            try:
                # readr keeps seconds as a double: microseconds may be one off.
                same = abs((datetime.datetime.fromisoformat(v[1]) - datetime.datetime.fromisoformat(e)).total_seconds()) < 2e-6
            except ValueError:
                same = False
            return None if same else "another date"
        if isinstance(v, bool):
            return None if e.lower() == str(v).lower() else "another boolean"
        try:
            x = float(e)
        except ValueError:
            return "a text expected"
        if isinstance(v, float) and math.isnan(v) and math.isnan(x):
            return None
        if not _is_num(v):
            return "another number"
        if re.fullmatch(r"[+-]?\d+", e) and math.isfinite(v) and int(v) != int(e):
            return "digits lost"
        return None if self._close(reader, float(v), x) else "another number"

    def summary(self, path):
        lines = collections.defaultdict(list)
        for (reader, fmt, form, table, kind), (n, bad) in sorted(self.tally.items()):
            lines[(reader, fmt, form)].append(f"{table}.{kind} {n - bad}/{n}")
        print("readers: columns loaded right / columns checked, per reader, format and non-finite form:")
        for (reader, fmt, form), parts in sorted(lines.items()):
            print(f"  {reader:8} {fmt:5} {form:8} " + ", ".join(parts))
        if self.inexact:
            print("readers: values a little off (default float parser not correctly rounded): "
                  + ", ".join(f"{r} {n}" for r, n in sorted(self.inexact.items())))
        if self.max_ulps:
            print("readers: largest distance: " + ", ".join(f"{r} {n} units in the last place ({self.max_relative[r]:.1e} relative)"
                                                          for r, n in sorted(self.max_ulps.items())))
        for what, n in sorted(self.notes.items(), key=str):
            print(f"readers: note: {n} x {what}")
        print(f"readers: {len(self.measured_failures)} failures of readers given the other form (measured, not required)")
        for f in self.measured_failures[:40]:
            print("  measured: " + f)
        for f in self.failures[:200]:
            print("FAIL " + f)
        with open(path, "w") as out:
            json.dump({"tally": {"|".join(k): v for k, v in self.tally.items()}, "failures": self.failures,
                       "measured_failures": self.measured_failures}, out, indent=1)
        print(f"readers: {len(self.failures)} failures")
        return not self.failures
