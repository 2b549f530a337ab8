#!/usr/bin/env bash
# The database readers' CPU time and peak memory (issue 23, "the database reader streams";
# bench/export_memory.sh is export alone in more shapes): a campaign of bench/make_campaign_logs.py
# (20 experiments of 5 problems in two OMPL versions, 10 planners, progress rows) merged into a
# database of RUNS runs, for each RUNS of the list (default 100000 and 1000000). For each:
# `merge` of its logs (what writing the database costs), `export --to csv|json|log`, `report`,
# and `compare` of the two versions; CPU = user + system of /usr/bin/time -v (the shared
# machine disturbs it less than wall time), peak = maximum resident set. Prints a table and
#   TABLE|<job>|<figure>|-|-
# lines for bench/run_all.sh.
#
#   bench/read_speed.sh [BUILD_DIR] [RUNS...]      (default: build, RUNS from $READ_SPEED_RUNS
#                                                   or 100000 1000000)
set -euo pipefail

build=$(realpath "${1:-build}")
shift || true
sizes=("$@")
((${#sizes[@]} > 0)) || read -r -a sizes <<< "${READ_SPEED_RUNS:-100000 1000000}"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
benchlog=$build/bin/benchlog
for exe in "$benchlog" /usr/bin/time; do
  [[ -x $exe ]] || { echo "missing $exe: cmake --build $build --target benchlog" >&2; exit 2; }
done

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-read-speed-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

measure() {   # command...: sets cpu (user + system, s) and rss (MB); exit 1 (regression) is fine
  local rc=0
  /usr/bin/time -v "$@" > out.txt 2> time.txt || rc=$?
  if ((rc > 1)); then echo "failed ($rc): $*" >&2; tail -3 time.txt >&2; exit 1; fi
  rss=$(awk -F': ' '/Maximum resident set size/ { printf "%.0f", $2 / 1024 }' time.txt)
  cpu=$(awk -F': ' '/User time|System time/ { s += $2 } END { printf "%.2f", s }' time.txt)
}

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs"
printf '%-10s %-8s %8s %9s\n' runs job "CPU s" "peak MB"
table=()
for runs in "${sizes[@]}"; do
  # 10 planners x 20 experiments: RUNS / 200 runs per planner and experiment.
  rm -rf logs db.db exported
  /usr/bin/python3 "$here/make_campaign_logs.py" logs --runs $(( runs / 200 )) --planners 10 > /dev/null
  measure "$benchlog" merge -q -d db.db logs/*.log
  rm -rf logs
  printf '%-10s %-8s %8s %9s\n' "$runs" merge "$cpu" "$rss"
  merge_cpu=$cpu
  versions=$(sqlite3 -readonly db.db "SELECT DISTINCT version FROM experiments ORDER BY version" 2>/dev/null || true)
  figures=()
  for job in csv json log report compare; do
    rm -rf exported report.html
    case $job in
      report) measure "$benchlog" report db.db -o report.html ;;
      compare) measure "$benchlog" compare db.db --baseline "version=$(head -n 1 <<< "$versions")" --candidate "version=$(tail -n 1 <<< "$versions")" ;;
      *) measure "$benchlog" export db.db --to "$job" -o exported ;;
    esac
    printf '%-10s %-8s %8s %9s\n' "$runs" "$job" "$cpu" "$rss"
    figures+=("$cpu s, $rss MB")
  done
  rm -rf exported report.html db.db
  table+=("TABLE|$runs runs: merge CPU|$merge_cpu s|-|-")
  table+=("TABLE|$runs runs: export --to csv CPU, peak memory|${figures[0]}|-|-")
  table+=("TABLE|$runs runs: export --to json CPU, peak memory|${figures[1]}|-|-")
  table+=("TABLE|$runs runs: export --to log CPU, peak memory|${figures[2]}|-|-")
  table+=("TABLE|$runs runs: report CPU, peak memory|${figures[3]}|-|-")
  table+=("TABLE|$runs runs: compare of two versions CPU, peak memory|${figures[4]}|-|-")
done
printf '%s\n' "${table[@]}"
