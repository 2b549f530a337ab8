#!/usr/bin/env bash
# Merge throughput into PostgreSQL with 1, 2 and 4 concurrent `benchlog merge`
# processes, next to one `benchlog merge` into SQLite, on the same generated logs.
#   bench/postgres_throughput.sh [BENCHLOG] [LOGS] [RUNS_PER_LOG]
# BENCHLOG defaults to build/bin/benchlog; 16 logs of 20000 runs (and 10 progress
# samples per run) by default. It starts its own throwaway cluster (durable
# settings: fsync on) through tests/database/postgres/cluster.sh and removes it at the end.
# Each figure is the best of 2 rounds, each into a fresh database (WARM=1: see below).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
benchlog="${1:-$root/build/bin/benchlog}"
logs="${2:-16}"
runs="${3:-20000}"
work="$(mktemp -d /tmp/benchlog-pgbench.XXXXXX)"
state="$work/cluster.state"
trap 'sh "$root/tests/database/postgres/cluster.sh" stop "$state" || true; rm -rf "$work"' EXIT

sh "$root/tests/database/postgres/cluster.sh" start "$state" fsync=on full_page_writes=on synchronous_commit=on max_wal_size=4GB >/dev/null
socket="$(sed -n 1p "$state")"
user="$(sed -n 2p "$state")"
admin() { PGOPTIONS='-c client_min_messages=warning' psql -X -q -h "$socket" -p 5432 -U "$user" -d postgres -c "$1" >/dev/null; }

python3 - "$work" "$logs" "$runs" <<'EOF'
import sys
work, logs, runs = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
for k in range(logs):
    out = [f"OMPL version 1.6.0", f"Experiment bench_{k}", "1 experiment properties", "obstacles INTEGER = 5",
           "Running on node%d" % k, "Starting at 2024-01-01 00:00:00", "<<<|", "setup", "|>>>", "<<<|", "cpu", "|>>>",
           "1 is the random seed", "5 seconds per run", "4096 MB per run", f"{runs} runs per planner",
           "1.0 seconds spent to collect the data", "0 enum types", "1 planners", "geometric_RRTstar",
           "2 common properties", "goal_bias = 0.05", f"range = {k % 4}", "6 properties for each run",
           "best cost REAL", "graph states INTEGER", "iterations INTEGER", "solved BOOLEAN", "time REAL", "solution length REAL", f"{runs} runs"]
    for i in range(runs):
        out.append(f"{1.5 + (i % 101) / 7:.6f}; {i % 977}; {i * 3}; {1 if i % 5 else 0}; 0.{(i * 37) % 100000:05d}; {2 + (i % 13) / 3:.5f}; ")
    out += ["3 progress properties for each run", "best cost REAL", "iterations INTEGER", "time REAL", f"{runs} runs"]
    for i in range(runs):
        out.append("".join(f"{2.0 - s / 10:.4f},{s * 100},{0.05 * (s + 1):.2f},;" for s in range(10)))
    out.append(".")
    with open(f"{work}/log{k:03d}.log", "w") as f:
        f.write("\n".join(out) + "\n")
EOF
# WARM=1: each fresh database first gets a one-run log with the campaign's columns
# (untimed), as after the first log of a campaign: no timed log adds a column.
warm="${WARM:-0}"
python3 - "$work" <<'EOF2'
import sys
work = sys.argv[1]
out = ["OMPL version 1.6.0", "Experiment warmup", "1 experiment properties", "obstacles INTEGER = 5", "Running on warmup",
       "Starting at 2024-01-01 00:00:00", "<<<|", "setup", "|>>>", "<<<|", "cpu", "|>>>", "1 is the random seed", "5 seconds per run",
       "4096 MB per run", "1 runs per planner", "1.0 seconds spent to collect the data", "0 enum types", "1 planners", "geometric_RRTstar",
       "2 common properties", "goal_bias = 0.05", "range = 9", "6 properties for each run", "best cost REAL", "graph states INTEGER",
       "iterations INTEGER", "solved BOOLEAN", "time REAL", "solution length REAL", "1 runs", "1.5; 1; 1; 1; 0.5; 2.5; ",
       "3 progress properties for each run", "best cost REAL", "iterations INTEGER", "time REAL", "1 runs", "2.0,100,0.05,;", "."]
open(f"{work}/warmup.log", "w").write("\n".join(out) + "\n")
EOF2
mapfile -t files < <(ls "$work"/log*.log)
total_runs=$((logs * runs))
mb=$(du -cm "${files[@]}" | tail -1 | cut -f1)
echo "workload: $logs logs, $total_runs runs, $((total_runs * 10)) progress rows, ${mb} MB; $(nproc) cores"

now() { date +%s.%N; }
# CPU seconds used by the server so far: the postmaster and its children, those that
# have exited (cutime, cstime) and those still running (utime, stime).
postmaster="$(head -1 "$socket/data/postmaster.pid")"
server_cpu() {
  local ticks; ticks=$(getconf CLK_TCK)
  # cat, not awk, opens the files: a backend may exit between pgrep and the read.
  { cat "/proc/$postmaster/stat" $(pgrep -P "$postmaster" | sed 's|.*|/proc/&/stat|') 2>/dev/null || true; } | awk -v pm="$postmaster" -v hz="$ticks" '
    { pid = $1; sub(/^.*\) /, ""); split($0, f, " ")
      if (pid == pm) t += f[12] + f[13] + f[14] + f[15]; else t += f[12] + f[13] }
    END { printf "%.2f", t / hz }'
}
# CPU seconds of the writers: the children this shell has waited for.
# (`times` in the shell itself: in a pipe or $( ) it would see a fresh subshell.)
client_cpu() { times >"$work/times"; tail -1 "$work/times" | awk '{ split($0, f, /[ms ]+/); printf "%.2f", f[1] * 60 + f[2] + f[3] * 60 + f[4] }'; }
best() { printf '%s\n' "$@" | sort -g | head -1; }

sqlite_times=()
for round in 1 2; do
  rm -f "$work/bench.db"
  if [[ "$warm" == 1 ]]; then "$benchlog" merge -q -d "$work/bench.db" "$work/warmup.log"; fi
  t0=$(now)
  "$benchlog" merge -q -d "$work/bench.db" "${files[@]}"
  sqlite_times+=("$(echo "$(now) - $t0" | bc)")
done
t=$(best "${sqlite_times[@]}")
printf 'sqlite      1 writer : %6.2f s  %8.0f runs/s\n' "$t" "$(echo "$total_runs / $t" | bc -l)"

for writers in 1 2 4; do
  times=()
  server=()
  client=()
  waits=()
  for round in 1 2; do
    db="bench_${writers}_${round}"
    admin "DROP DATABASE IF EXISTS $db"
    admin "CREATE DATABASE $db"
    uri="postgresql:///$db?host=$socket&port=5432&user=$user"
    "$benchlog" migrate -q "$uri"
    if [[ "$warm" == 1 ]]; then "$benchlog" merge -q -d "$uri" "$work/warmup.log"; fi
    t0=$(now)
    s0=$(server_cpu)
    client_cpu >"$work/c0"
    # Every 0.2 s: how many writers' backends are working, and how many wait for a lock.
    ( while :; do psql -X -At -h "$socket" -p 5432 -U "$user" -d postgres -c \
        "SELECT count(*) FILTER (WHERE state = 'active'), count(*) FILTER (WHERE wait_event_type = 'Lock') FROM pg_stat_activity WHERE datname = '$db' AND pid <> pg_backend_pid()" 2>/dev/null || true
        sleep 0.2; done >"$work/samples" ) &
    sampler=$!
    pids=()
    for ((w = 0; w < writers; ++w)); do
      mine=()
      for ((i = w; i < logs; i += writers)); do mine+=("${files[$i]}"); done
      "$benchlog" merge -q -d "$uri" "${mine[@]}" &
      pids+=($!)
    done
    for p in "${pids[@]}"; do wait "$p"; done
    times+=("$(echo "$(now) - $t0" | bc)")
    kill "$sampler" 2>/dev/null || true
    wait "$sampler" 2>/dev/null || true
    waits+=("$(awk -F'|' '$1 > 0 { n++; if ($2 > 0) w++ } END { printf "%d of %d", w, n }' "$work/samples")")
    server+=("$(echo "$(server_cpu) - $s0" | bc)")
    client_cpu >"$work/c1"
    client+=("$(echo "$(cat "$work/c1") - $(cat "$work/c0")" | bc)")
    got=$(psql -X -At -h "$socket" -p 5432 -U "$user" -d "$db" -c "SELECT count(*) FROM runs")
    [[ "$warm" == 1 ]] && got=$((got - 1))
    [[ "$got" == "$total_runs" ]] || { echo "postgres: $got runs, expected $total_runs" >&2; exit 1; }
  done
  t=$(best "${times[@]}")
  sc=$(best "${server[@]}")
  cc=$(best "${client[@]}")
  printf 'postgresql  %d writer%s: %6.2f s  %8.0f runs/s  (server %5.2f CPU s, writers %5.2f CPU s: %4.2f cores busy; samples with a writer waiting for a lock: %s)\n' "$writers" \
    "$([[ $writers == 1 ]] && echo ' ' || echo s)" "$t" "$(echo "$total_runs / $t" | bc -l)" "$sc" "$cc" "$(echo "($sc + $cc) / $t" | bc -l)" "${waits[-1]}"
done
echo "load average after the run: $(cut -d' ' -f1-3 /proc/loadavg)"
