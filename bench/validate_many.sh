#!/usr/bin/env bash
# Usage: bench/validate_many.sh [BUILD_DIR]     (default: build)
#   `benchlog validate -q` of the 684-log set of bench/make_many_logs.sh with
#   -j 1 and with the default -j (one job per core), side by side with
#   ompl_benchmark_statistics reading the same logs into a database (once).
#   Prints wall and CPU time (user + system) and CPU / wall, which says how many
#   cores the default -j kept busy; ends with TABLE|... lines for bench/run_all.sh.
set -euo pipefail

build=${1:-build}
benchlog="$build/bin/benchlog"
reference=/usr/bin/ompl_benchmark_statistics
[[ -x $benchlog ]] || { echo "missing $benchlog: cmake --build $build --target benchlog" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-validate-many-XXXXXX")
trap 'rm -rf "$work"' EXIT
"$(dirname "$0")/make_many_logs.sh" "$work/logs" > /dev/null
logs=("$work"/logs/*.log)
cat "${logs[@]}" > /dev/null   # all read from the page cache

# run COMMAND...: sets wall and cpu (seconds).
run() {
  local TIMEFORMAT='%3R %3U %3S' status=0
  { time "$@" > "$work/out" 2>&1 || status=$?; } 2> "$work/time"
  (( status == 0 )) || { echo "failed ($status): ${*:1:4} ..." >&2; tail -3 "$work/out" >&2; exit 1; }
  read -r wall user sys < "$work/time"
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
}
best() {   # best of 3 by wall time: sets best_wall, best_cpu
  best_wall="" best_cpu=""
  for _ in 1 2 3; do
    run "$@"
    if [[ -z $best_wall ]] || awk -v t="$wall" -v b="$best_wall" 'BEGIN { exit !(t < b) }'; then best_wall=$wall; best_cpu=$cpu; fi
  done
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if( b <= 0 ) b = 0.001; printf "%.2f", a / b }'; }

echo "${#logs[@]} logs, $(cat "${logs[@]}" | wc -c) bytes; load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs"
best "$benchlog" validate -q -j 1 "${logs[@]}"
printf '%-34s %7s s wall %7s s CPU   CPU/wall %s   (best of 3)\n' "benchlog validate -j 1" "$best_wall" "$best_cpu" "$(ratio "$best_cpu" "$best_wall")"
one_wall=$best_wall
best "$benchlog" validate -q "${logs[@]}"
busy=$(ratio "$best_cpu" "$best_wall")
printf '%-34s %7s s wall %7s s CPU   CPU/wall %s   (best of 3)\n' "benchlog validate (-j $(nproc))" "$best_wall" "$best_cpu" "$busy"
many_wall=$best_wall

if [[ -x $reference ]]; then
  run "$reference" -d "$work/reference.db" "${logs[@]}"
  printf '%-34s %7s s wall %7s s CPU\n' "ompl_benchmark_statistics" "$wall" "$cpu"
  echo "TABLE|validate ${#logs[@]} logs, -j $(nproc), wall|$many_wall s (CPU/wall $busy)|$wall s|$(ratio "$wall" "$many_wall")x"
else
  echo "($reference is not installed: no comparison)"
  echo "TABLE|validate ${#logs[@]} logs, -j $(nproc), wall|$many_wall s (CPU/wall $busy)|-|-"
fi
echo "TABLE|validate ${#logs[@]} logs, -j $(nproc) against -j 1, wall|$many_wall s|-|$(ratio "$one_wall" "$many_wall")x"
