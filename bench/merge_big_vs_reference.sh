#!/usr/bin/env bash
# One big log merged side by side (issue 3, kept at its floor by issue 16):
# bench/merge_benchmark.cpp on a generated 20 MB log (about 100,000 runs):
# `benchlog merge` (best of 5), Debian's ompl_benchmark_statistics (best of 2) and a
# bare prepared-statement insert of the same rows (the floor: SQLite's own cost),
# then the peak resident set of `benchlog merge` (/usr/bin/time -f %M) on that log
# and on one 4 times larger. Prints the benchmark's report and its
#   TABLE|<job>|<benchlog figure>|<reference figure>|<ratio>
# lines for bench/run_all.sh.
#
#   bench/merge_big_vs_reference.sh [BUILD_DIR]     (default: build)
set -euo pipefail

build=${1:-build}
bench="$build/bin/merge_benchmark"
[[ -x $bench ]] || { echo "missing $bench: cmake --build $build --target merge_benchmark" >&2; exit 2; }
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs"
# Only the one-log contenders; the eight-log runs are the many-log script's job.
"$bench" --benchmark_filter='BM_bare_insert|BM_benchlog_merge/|BM_reference'
