#!/usr/bin/env bash
# Many small logs merged side by side (issue 16, item 3): the 684-log set of
# bench/make_many_logs.sh (the 18 logs of ../shared/corpus/public that the
# reference reads, each 38 times with its host line made unique) merged into a new
# database by `benchlog merge` (best of 3) and by Debian's ompl_benchmark_statistics
# (once: it is the slow one), in the same run, from the page cache, in two orders of
# the same files: interleaved (c01__a, c01__b, ..., c02__a: the order the copies were
# made in) and grouped (the copies of each log one after another, as a glob of one
# campaign's folder gives). The reference's speed depends on the order (a log like the
# one before it adds no columns), benchlog's does not; both are printed. Prints wall and
# CPU time (user + system), CPU/wall for benchlog (how many cores it kept busy),
# the fdatasync/fsync calls of each (strace -f -c, a run of its own), checks that
# the two databases hold the same rows, and ends with the lines
#   TABLE|<job>|<benchlog figure>|<reference figure>|<ratio>
# that bench/run_all.sh collects into the README's speed table.
#
#   bench/merge_many_vs_reference.sh [BUILD_DIR]     (default: build)
# Environment: BENCHLOG_MERGE_ARGS="--commit-every 1" (more options for benchlog).
# Exit 1 when the databases differ or benchlog is under 5x the reference's wall time in the
# interleaved order (in the grouped order the reference is several times faster: no target).
set -euo pipefail

build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
benchlog="$build/bin/benchlog"
reference=/usr/bin/ompl_benchmark_statistics
[[ -x $benchlog ]] || { echo "missing $benchlog: cmake --build $build --target benchlog" >&2; exit 2; }
[[ -x $reference ]] || { echo "missing $reference (Debian package ompl-demos / libompl-dev)" >&2; exit 2; }
command -v sqlite3 > /dev/null || { echo "missing sqlite3 (Debian package sqlite3)" >&2; exit 2; }
read -r -a extra <<< "${BENCHLOG_MERGE_ARGS:-}"

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-merge-many-XXXXXX")
trap 'rm -rf "$work"' EXIT
bash "$here/make_many_logs.sh" "$work/logs" > /dev/null
logs=( "$work"/logs/*.log )
cat "${logs[@]}" > /dev/null   # both read them from the page cache
mb=$(du -cb "${logs[@]}" | tail -1 | awk '{ printf "%.0f", $1 / 1e6 }')

# run COMMAND...: sets wall and cpu (seconds, bash's own timing) and rss (peak
# resident set in MiB, /usr/bin/time -f %M, when it is installed).
run() {
  local TIMEFORMAT='%3R %3U %3S' status=0 meter=()
  [[ -x /usr/bin/time ]] && meter=(/usr/bin/time -f %M -o "$work/rss")
  { time "${meter[@]}" "$@" > "$work/out" 2>&1 || status=$?; } 2> "$work/time"
  (( status == 0 )) || { echo "failed ($status): $*" >&2; tail -3 "$work/out" >&2; exit 1; }
  read -r wall user sys < "$work/time"
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
  rss=$( [[ -s $work/rss ]] && awk '{ printf "%.0f", $1 / 1024 }' "$work/rss" || echo "?")
}
fresh() { rm -f "$1" "$1-journal" "$1-wal" "$1-shm"; }
# syncs COMMAND...: the fdatasync and fsync calls the command makes.
syncs() {
  if command -v strace > /dev/null; then
    strace -f -c -e trace=fdatasync,fsync -o "$work/strace" "$@" > /dev/null 2>&1 || true
    awk '$NF == "fdatasync" || $NF == "fsync" { n += $(NF - 1) } END { print n + 0 }' "$work/strace"
  else
    echo "?"
  fi
}

# The grouped order: sorted by the log's name, then by the copy.
mapfile -t grouped < <(printf '%s\n' "${logs[@]}" | awk -F'__' '{ print $2 "\t" $0 }' | sort | cut -f2-)

# merge_both ORDER_NAME FILES...: benchlog best of 3 and the reference once, into fresh
# databases; sets best_wall best_cpu ours_rss ref_wall ref_cpu ref_rss.
merge_both() {
  local name=$1; shift
  best_wall="" best_cpu="" ours_rss=""
  for _ in 1 2 3; do
    fresh "$work/benchlog-$name.db"
    run "$benchlog" merge -q "${extra[@]}" -d "$work/benchlog-$name.db" "$@"
    ours_rss=$rss
    if [[ -z $best_wall ]] || awk -v t="$wall" -v b="$best_wall" 'BEGIN { exit !(t < b) }'; then best_wall=$wall; fi
    if [[ -z $best_cpu ]] || awk -v t="$cpu" -v b="$best_cpu" 'BEGIN { exit !(t < b) }'; then best_cpu=$cpu; fi
  done
  fresh "$work/reference-$name.db"
  run "$reference" -d "$work/reference-$name.db" "$@"
  ref_wall=$wall ref_cpu=$cpu ref_rss=$rss
}
merge_both grouped "${grouped[@]}"
g_wall=$best_wall g_cpu=$best_cpu g_ref_wall=$ref_wall g_ref_cpu=$ref_cpu
merge_both interleaved "${logs[@]}"
cp "$work/benchlog-interleaved.db" "$work/benchlog.db"
cp "$work/reference-interleaved.db" "$work/reference.db"

fresh "$work/sync.db"
ours_syncs=$(syncs "$benchlog" merge -q "${extra[@]}" -d "$work/sync.db" "${logs[@]}")
fresh "$work/sync.db"
ref_syncs=$(syncs "$reference" -d "$work/sync.db" "${logs[@]}")

# The same rows: every table both ways (EXCEPT), but for the fixes benchlog makes
# on purpose in these logs (spec/database.md): experiment names kept whole (the
# reference keeps the last word), enum values a later log adds.
differences=0
compare() {   # compare LABEL SQL: SQL counts rows that differ
  local n
  n=$(sqlite3 "$work/benchlog.db" "ATTACH '$work/reference.db' AS r; $2")
  if [[ $n != 0 ]]; then
    echo "databases differ: $1: $n rows" >&2
    differences=$((differences + 1))
  fi
}
for t in plannerConfigs runs progress; do
  compare "$t rows only benchlog has" "SELECT count(*) FROM (SELECT * FROM main.$t EXCEPT SELECT * FROM r.$t)"
  compare "$t rows only the reference has" "SELECT count(*) FROM (SELECT * FROM r.$t EXCEPT SELECT * FROM main.$t)"
  compare "$t row count" "SELECT (SELECT count(*) FROM main.$t) - (SELECT count(*) FROM r.$t)"
done
compare "enums rows only the reference has" "SELECT count(*) FROM (SELECT * FROM r.enums EXCEPT SELECT * FROM main.enums)"
cols=$(sqlite3 "$work/reference.db" "SELECT group_concat('\"' || name || '\"', ', ') FROM pragma_table_info('experiments') WHERE name != 'name'")
compare "experiments rows only benchlog has" "SELECT count(*) FROM (SELECT $cols FROM main.experiments EXCEPT SELECT $cols FROM r.experiments)"
compare "experiments rows only the reference has" "SELECT count(*) FROM (SELECT $cols FROM r.experiments EXCEPT SELECT $cols FROM main.experiments)"
compare "experiment names" "SELECT count(*) FROM main.experiments a JOIN r.experiments b USING (id) WHERE a.name IS NOT b.name AND a.name NOT LIKE '% ' || b.name"
for t in experiments plannerConfigs enums runs progress; do
  compare "$t columns" "SELECT count(*) FROM (SELECT cid, name FROM pragma_table_info('$t') EXCEPT SELECT cid, name FROM r.pragma_table_info('$t'))"
done
rows=$(sqlite3 "$work/benchlog.db" "SELECT (SELECT count(*) FROM experiments) || ' experiments, ' || (SELECT count(*) FROM runs) || ' runs, ' || (SELECT count(*) FROM progress) || ' progress rows'")

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if( b <= 0 ) b = 0.001; printf "%.1f", a / b }'; }
cores=$(ratio "$best_cpu" "$best_wall")
echo "${#logs[@]} logs, $mb MB ($rows); load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs"
printf '%-28s %8s s wall %8s s CPU  CPU/wall %s  %6s syncs  %5s MiB  (best of 3)\n' "benchlog merge" "$best_wall" "$best_cpu" "$cores" "$ours_syncs" "$ours_rss"
printf '%-28s %8s s wall %8s s CPU  %16s %6s syncs  %5s MiB\n' "ompl_benchmark_statistics" "$ref_wall" "$ref_cpu" "" "$ref_syncs" "$ref_rss"
echo "grouped order (the copies of each log together): benchlog $g_wall s wall ($g_cpu s CPU), ompl_benchmark_statistics $g_ref_wall s wall ($g_ref_cpu s CPU)"
if (( differences == 0 )); then
  echo "the two databases hold the same rows (but for benchlog's documented fixes)"
fi
echo "TABLE|merge ${#logs[@]} small logs ($mb MB), interleaved, wall|$best_wall s|$ref_wall s|$(ratio "$ref_wall" "$best_wall")x"
echo "TABLE|merge ${#logs[@]} small logs ($mb MB), grouped by log, wall|$g_wall s|$g_ref_wall s|$(ratio "$g_ref_wall" "$g_wall")x"
echo "TABLE|merge ${#logs[@]} small logs ($mb MB), interleaved, CPU|$best_cpu s|$ref_cpu s|$(ratio "$ref_cpu" "$best_cpu")x"
echo "TABLE|merge ${#logs[@]} small logs ($mb MB), grouped by log, CPU|$g_cpu s|$g_ref_cpu s|$(ratio "$g_ref_cpu" "$g_cpu")x"
echo "TABLE|merge ${#logs[@]} small logs, cores busy (CPU/wall)|$cores|$(ratio "$ref_cpu" "$ref_wall")|-"
echo "TABLE|merge ${#logs[@]} small logs, fdatasync + fsync calls|$ours_syncs|$ref_syncs|-"
echo "TABLE|merge ${#logs[@]} small logs, peak memory (RSS)|$ours_rss MiB|$ref_rss MiB|-"
(( differences == 0 )) || exit 1
if awk -v a="$ref_wall" -v b="$best_wall" 'BEGIN { exit !(a / b < 5) }'; then
  echo "below the target of 5x the reference's wall time" >&2
  exit 1
fi
