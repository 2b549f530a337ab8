#!/usr/bin/env bash
# export's time and peak memory on big databases (issue 23, "the database reader streams"):
# the 20 MB log of validate_benchmark --write-log (one experiment, 106,590 runs) merged, cut
# to 100,000 runs and then copied with INSERT ... SELECT in sqlite3 (runs and their progress
# rows, ids shifted) to 1,000,000 runs in the same experiment (the database of issue 23: 196 MB)
# and to 1,000,000 runs in 10 experiments of 100,000. For each: wall time and maximum resident
# set (/usr/bin/time -v; CPU = user + system) of `export --to csv|json|jsonl|log`, next to `merge` of the exported
# logs into a fresh database (what writing the same database costs). Prints
#   TABLE|<job>|<benchlog figure>|-|-
# lines for bench/run_all.sh.
#
#   bench/export_memory.sh [BUILD_DIR] [--old BENCHLOG]   (default: build; --old: another
#                                                          benchlog, e.g. main's, side by side)
set -euo pipefail

build=$(realpath "${1:-build}")
old=""
[[ ${2:-} == --old ]] && old=$(realpath "$3")
bench="$build/bin/validate_benchmark"
benchlog="$build/bin/benchlog"
for exe in "$bench" "$benchlog" /usr/bin/time; do
  [[ -x $exe ]] || { echo "missing $exe: cmake --build $build --target validate_benchmark benchlog" >&2; exit 2; }
done
command -v sqlite3 > /dev/null || { echo "missing sqlite3 (apt-get install sqlite3)" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-export-memory-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bench" --write-log=big.log > /dev/null
"$benchlog" merge --database base.db big.log > /dev/null
base=100000
sqlite3 base.db "DELETE FROM progress WHERE runid > $base; DELETE FROM runs WHERE id > $base; VACUUM;"
[[ $(sqlite3 base.db "SELECT count(*), min(id), max(id) FROM runs") == "$base|1|$base" ]] || { echo "unexpected run ids in base.db" >&2; exit 1; }

# copies DB N: the runs of base.db N times in one experiment (ids shifted by k * base).
run_columns=$(sqlite3 base.db "SELECT group_concat('\"' || name || '\"', ', ') FROM pragma_table_info('runs') WHERE name <> 'id'")
progress_columns=$(sqlite3 base.db "SELECT group_concat('\"' || name || '\"', ', ') FROM pragma_table_info('progress') WHERE name <> 'runid'")
one_experiment() {
  cp base.db "$1"
  local sql="BEGIN;"
  for (( k = 1; k < $2; ++k )); do
    sql+="INSERT INTO runs (id, $run_columns) SELECT id + $(( k * base )), $run_columns FROM runs WHERE id <= $base;"
    sql+="INSERT INTO progress (runid, $progress_columns) SELECT runid + $(( k * base )), $progress_columns FROM progress WHERE runid <= $base;"
  done
  sqlite3 "$1" "$sql COMMIT;"
}
# The same runs, each copy in an experiment of its own (a copy of experiment 1).
many_experiments() {
  one_experiment "$1" "$2"
  local experiment_columns
  experiment_columns=$(sqlite3 base.db "SELECT group_concat('\"' || name || '\"', ', ') FROM pragma_table_info('experiments') WHERE name NOT IN ('id', 'name')")
  local sql="BEGIN;"
  for (( k = 1; k < $2; ++k )); do
    sql+="INSERT INTO experiments (id, name, $experiment_columns) SELECT $(( k + 1 )), name || ' $k', $experiment_columns FROM experiments WHERE id = 1;"
    sql+="UPDATE runs SET experimentid = $(( k + 1 )) WHERE id > $(( k * base )) AND id <= $(( (k + 1) * base ));"
  done
  sqlite3 "$1" "$sql COMMIT;"
}

measure() {   # command...: sets wall, cpu (user + system, s) and rss (MB)
  /usr/bin/time -v "$@" > out.txt 2> time.txt || { echo "failed: $*" >&2; tail -3 time.txt >&2; exit 1; }
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + p[i]; printf "%.2f", s }' time.txt)
  rss=$(awk -F': ' '/Maximum resident set size/ { printf "%.0f", $2 / 1024 }' time.txt)
  cpu=$(awk -F': ' '/User time|System time/ { s += $2 } END { printf "%.2f", s }' time.txt)
}

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs"
printf '%-34s %-7s %10s %10s %10s\n' database command "wall s" "CPU s" "peak MB"
table=()
for shape in "100000 1 one_experiment" "1000000 1 one_experiment" "1000000 10 many_experiments"; do
  read -r runs experiments make <<< "$shape"
  rm -f db.db
  "$make" db.db $(( runs / base ))
  db_mb=$(awk -v b="$(stat -c %s db.db)" 'BEGIN { printf "%.0f", b / 1e6 }')
  name="$runs runs, $experiments experiment(s), $db_mb MB"
  cpus="" peaks=""
  for exe in "$benchlog" $([[ $experiments == 1 ]] && echo "$old"); do
    tag=""
    [[ $exe == "$old" ]] && tag=" (old)"
    for to in csv json jsonl log; do
      if [[ $to == jsonl ]] && ! "$exe" export --help 2>&1 | grep -q jsonl; then
        # A build from before JSON Lines (bench/run_all.sh --old): "-" keeps the row's shape.
        [[ -z $tag ]] && cpus+="${cpus:+ / }-" && peaks+="${peaks:+ / }-"
        continue
      fi
      rm -rf exported
      measure "$exe" export db.db --to "$to" -o exported
      printf '%-34s %-7s %10s %10s %10s\n' "$name" "$to$tag" "$wall" "$cpu" "$rss"
      [[ -z $tag ]] && cpus+="${cpus:+ / }$cpu" && peaks+="${peaks:+ / }$rss"
    done
  done
  rm -rf exported fresh.db
  "$benchlog" export db.db --to log -o exported > /dev/null
  measure "$benchlog" merge --database fresh.db exported/*.log
  printf '%-34s %-7s %10s %10s %10s\n' "$name" "merge" "$wall" "$cpu" "$rss"
  # The README's lines: the database of issue 23 (1,000,000 runs in one experiment).
  if [[ $runs == 1000000 && $experiments == 1 ]]; then
    table+=("TABLE|export 1,000,000 runs ($db_mb MB database) --to csv / json / jsonl / log, peak memory (RSS)|$peaks MB|-|-")
    table+=("TABLE|export 1,000,000 runs --to csv / json / jsonl / log, CPU (merge of the same logs: $cpu s)|$cpus s|-|-")
  fi
done
printf '%s\n' "${table[@]}"
