#!/usr/bin/env bash
# Validation speed side by side, on the same 20 MB log in the same run (issue 2):
# `benchlog validate` (best of 5) and Debian's ompl_benchmark_statistics reading
# it into a database (once: it is the slow one). Prints MB/s and the ratio, by
# wall-clock time and by CPU time (user + system): on a shared, loaded machine
# only the CPU time says what the program costs.
#
#   bench/validate_vs_reference.sh [BUILD_DIR]     (default: build)
# The log is made by validate_benchmark --write-log (a real OMPL 1.5.2 log with its
# rows repeated); BENCHLOG_VALIDATE_MB=n makes another size. The target is
# 1,000 MB/s of wall-clock time on one core (issue 16): a note says when a run is
# below it; exit 1 when benchlog is below 300 MB/s of CPU time (a regression).
# Ends with TABLE|job|benchlog|reference|ratio lines for bench/run_all.sh.
set -euo pipefail

build=${1:-build}
bench="$build/bin/validate_benchmark"
benchlog="$build/bin/benchlog"
reference=/usr/bin/ompl_benchmark_statistics
for exe in "$bench" "$benchlog"; do
  [[ -x $exe ]] || { echo "missing $exe: cmake --build $build --target validate_benchmark benchlog" >&2; exit 2; }
done

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-validate-vs-reference-XXXXXX")
trap 'rm -rf "$work"' EXIT
log="$work/big.log"
"$bench" --write-log="$log"
bytes=$(stat -c %s "$log")
cat "$log" > /dev/null   # both read it from the page cache

# run COMMAND...: sets wall and cpu (seconds, bash's own timing: millisecond resolution).
run() {
  local TIMEFORMAT='%3R %3U %3S' status=0
  { time "$@" > "$work/out" 2>&1 || status=$?; } 2> "$work/time"
  (( status == 0 )) || { echo "failed ($status): $*" >&2; tail -3 "$work/out" >&2; exit 1; }
  read -r wall user sys < "$work/time"
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
}
rate() { awk -v b="$bytes" -v t="$1" 'BEGIN { if( t <= 0 ) t = 0.01; printf "%.0f", b / 1e6 / t }'; }

best_wall="" best_cpu=""
for _ in 1 2 3 4 5; do
  run "$benchlog" validate -q "$log"
  if [[ -z $best_wall ]] || awk -v t="$wall" -v b="$best_wall" 'BEGIN { exit !(t < b) }'; then best_wall=$wall; fi
  if [[ -z $best_cpu ]] || awk -v t="$cpu" -v b="$best_cpu" 'BEGIN { exit !(t < b) }'; then best_cpu=$cpu; fi
done
echo "log: $(awk -v b="$bytes" 'BEGIN { printf "%.1f", b / 1e6 }') MB, $(grep -c '' "$log") lines; load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs"
printf '%-28s %8s s wall %6s MB/s   %8s s CPU %6s MB/s   (best of 5)\n' "benchlog validate" "$best_wall" "$(rate "$best_wall")" "$best_cpu" "$(rate "$best_cpu")"

mb=$(awk -v b="$bytes" 'BEGIN { printf "%.0f", b / 1e6 }')
if [[ -x $reference ]]; then
  run "$reference" -d "$work/reference.db" "$log"
  printf '%-28s %8s s wall %6s MB/s   %8s s CPU %6s MB/s\n' "ompl_benchmark_statistics" "$wall" "$(rate "$wall")" "$cpu" "$(rate "$cpu")"
  by_wall=$(awk -v a="$wall" -v b="$best_wall" 'BEGIN { if( b <= 0 ) b = 0.001; printf "%.0f", a / b }')
  by_cpu=$(awk -v a="$cpu" -v b="$best_cpu" 'BEGIN { if( b <= 0 ) b = 0.001; printf "%.0f", a / b }')
  echo "benchlog validate is ${by_wall}x faster by wall-clock time, ${by_cpu}x by CPU time"
  echo "TABLE|validate one ${mb} MB log, wall|$(rate "$best_wall") MB/s|$(rate "$wall") MB/s|${by_wall}x"
  echo "TABLE|validate one ${mb} MB log, CPU|$(rate "$best_cpu") MB/s|$(rate "$cpu") MB/s|${by_cpu}x"
else
  echo "($reference is not installed: no comparison)"
  echo "TABLE|validate one ${mb} MB log, wall|$(rate "$best_wall") MB/s|-|-"
  echo "TABLE|validate one ${mb} MB log, CPU|$(rate "$best_cpu") MB/s|-|-"
fi
if awk -v s="$(rate "$best_wall")" 'BEGIN { exit !(s < 1000) }'; then
  echo "note: below the target of 1000 MB/s wall-clock time (load average $(cut -d' ' -f1 /proc/loadavg))" >&2
fi
if awk -v s="$(rate "$best_cpu")" 'BEGIN { exit !(s < 300) }'; then
  echo "below 300 MB/s of CPU time" >&2
  exit 1
fi
