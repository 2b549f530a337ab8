#!/usr/bin/env bash
# The Python module's read speed (issue 13): benchlog.read(LOG).runs() of the 20 MB,
# 100,000-run log (validate_benchmark --write-log) into a pandas DataFrame, next to
# pandas.read_csv of the same table's CSV (benchlog convert --to csv), in the same run.
# Best of 3 of each, wall-clock and CPU time (user + system of the process, all threads).
#
#   bench/python_read_speed.sh [BUILD_DIR]     (default: build; the module in BUILD_DIR/python)
# PYTHON picks the interpreter (default /usr/bin/python3, the one the module was built for).
# Exit 1 when read().runs() takes 1 s of CPU time or more.
set -euo pipefail

build=${1:-build}
python=${PYTHON:-/usr/bin/python3}
for exe in "$build/bin/validate_benchmark" "$build/bin/benchlog"; do
  [[ -x $exe ]] || { echo "missing $exe: cmake --build $build --target validate_benchmark benchlog benchlog_python" >&2; exit 2; }
done
[[ -d $build/python/benchlog ]] || { echo "missing $build/python/benchlog: configure with -DBENCHLOG_PYTHON=ON" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-python-read-XXXXXX")
trap 'rm -rf "$work"' EXIT
"$build/bin/validate_benchmark" --write-log="$work/big.log"
"$build/bin/benchlog" convert "$work/big.log" --to csv -o "$work/runs.csv"
cat "$work/big.log" "$work/runs.csv" > /dev/null   # both from the page cache

PYTHONPATH="$build/python" "$python" - "$work/big.log" "$work/runs.csv" <<'PY'
import os
import sys
import time

import pandas

import benchlog

log, csv = sys.argv[1], sys.argv[2]


def best_of_3(job):
    walls, cpus = [], []
    for _ in range(3):
        wall, cpu = time.perf_counter(), time.process_time()
        result = job()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return min(walls), min(cpus), result


ours_wall, ours_cpu, runs = best_of_3(lambda: benchlog.read(log).runs())
theirs_wall, theirs_cpu, table = best_of_3(lambda: pandas.read_csv(csv))
runs = runs.drop(columns=[c for c in ("experimentid", "run") if c not in table.columns])   # keys an older CSV lacks
assert list(runs.columns) == list(table.columns) and runs.shape == table.shape
mb = os.path.getsize(log) / 1e6
print(f"log: {mb:.1f} MB, {runs.shape[0]} runs x {runs.shape[1]} columns; CSV {os.path.getsize(csv) / 1e6:.1f} MB; "
      f"load average {' '.join(open('/proc/loadavg').read().split()[:3])} on {os.cpu_count()} CPUs")
print(f"{'benchlog.read(log).runs()':28} {ours_wall:7.3f} s wall {ours_cpu:7.3f} s CPU   (best of 3)")
print(f"{'pandas.read_csv(csv)':28} {theirs_wall:7.3f} s wall {theirs_cpu:7.3f} s CPU   (best of 3)")
print(f"read().runs() / read_csv: {ours_cpu / theirs_cpu:.2f}x the CPU time, {ours_wall / theirs_wall:.2f}x the wall time "
      f"(read() also validates the log and keeps its document)")
print(f"TABLE|Python: benchlog.read(log).runs() of the {mb:.0f} MB log into pandas, CPU|{ours_cpu:.2f} s|-|"
      f"pandas.read_csv of its CSV {theirs_cpu:.2f} s")
if ours_cpu >= 1.0:
    print("read().runs() is above the target of 1 s", file=sys.stderr)
    sys.exit(1)
PY
