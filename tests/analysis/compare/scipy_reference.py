"""The scipy side of the differential tests of benchlog compare: one process for every case.

usage: scipy_reference.py CASES OUT
CASES holds one JSON object per line:
  {"id": 1, "kind": "mwu", "method": "exact"|"asymptotic", "x": [...], "y": [...]}
      -> scipy.stats.mannwhitneyu(y, x, alternative="two-sided", method=...): U and p
  {"id": 2, "kind": "fisher", "table": [[a, b], [c, d]]}
      -> scipy.stats.fisher_exact(table): p
OUT gets one line per case: id followed by the numbers (repr, full precision).
"""
import json
import sys

from scipy import stats

with open(sys.argv[1], encoding="utf-8") as cases, open(sys.argv[2], "w", encoding="utf-8") as out:
    for line in cases:
        case = json.loads(line)
        if case["kind"] == "mwu":
            r = stats.mannwhitneyu(case["y"], case["x"], alternative="two-sided", method=case["method"])
            values = [r.statistic, r.pvalue]
        else:
            values = [stats.fisher_exact(case["table"])[1]]
        out.write(" ".join([str(case["id"])] + [repr(float(v)) for v in values]) + "\n")
