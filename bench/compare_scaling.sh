#!/usr/bin/env bash
# How `benchlog compare` scales: two databases of N runs a side (one planner, one
# experiment), N = 1,000 to 100,000, without ties (continuous times and lengths) and
# with ties (every attribute rounded to a few dozen values, as integer attributes such
# as segments and states are), every attribute compared (--attribute all). Prints the
# wall and CPU time and the peak memory of each call, and TABLE lines for run_all.sh.
#
#   bench/compare_scaling.sh [BUILD_DIR] [N...]     (default: build; 1000 2000 5000 10000 20000 50000 100000)
set -euo pipefail

build=$(cd "${1:-build}" && pwd)
shift || true
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(1000 2000 5000 10000 20000 50000 100000)
benchlog=$build/bin/benchlog
[[ -x $benchlog ]] || { echo "no $benchlog: build the benchlog target" >&2; exit 2; }
python=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-compare-scaling-XXXXXX")
trap 'rm -rf "$work"' EXIT

# make_db FILE N TIED SEED FACTOR
make_db() {
  "$python" - "$@" <<'PY'
import math, random, sqlite3, sys
path, n, tied, seed, factor = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1", int(sys.argv[4]), float(sys.argv[5])
rng = random.Random(seed)
db = sqlite3.connect(path)
db.executescript("""
CREATE TABLE experiments(id INTEGER PRIMARY KEY, name TEXT, totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
  version TEXT, hostname TEXT, cpuinfo TEXT, date TEXT, seed TEXT, setup TEXT);
CREATE TABLE plannerConfigs(id INTEGER PRIMARY KEY, name TEXT NOT NULL, settings TEXT);
CREATE TABLE runs(id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER, time REAL, solved BOOLEAN,
  solution_length REAL, graph_states INTEGER, solution_segments INTEGER, simplification_time REAL);
INSERT INTO experiments VALUES(1, 'maze', 0, 5, 4096, 0, 'OMPL 1.6.0', 'host', '', '2026-12-22 08:00:00', '1', '');
INSERT INTO plannerConfigs VALUES(1, 'geometric_RRTConnect', '');
""")
rows = []
for i in range(n):
    t = math.exp(rng.gauss(-3, 0.6)) * factor
    length = rng.gauss(10, 1)
    states = rng.gauss(200, 40)
    segments = rng.gauss(12, 3)
    simp = math.exp(rng.gauss(-8, 0.3))
    if tied:
        t, length, simp = round(t, 3), round(length, 1), round(simp, 5)
    rows.append((1, 1, min(t, 5), 1 if t <= 5 else 0, length, int(states), int(segments), simp))
db.executemany("INSERT INTO runs(experimentid, plannerid, time, solved, solution_length, graph_states, solution_segments, simplification_time) VALUES(?,?,?,?,?,?,?,?)", rows)
db.commit()
PY
}

echo "benchlog compare, two databases of N runs a side, --attribute all (6 rows: solved, time and 4 other attributes); load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%8s  %-6s  %8s  %8s  %8s\n' N ties wall_s cpu_s peak_MB
for n in "${sizes[@]}"; do
  for tied in 0 1; do
    make_db "$work/a.db" "$n" "$tied" 1 1.0
    make_db "$work/b.db" "$n" "$tied" 2 1.05
    rm -f "$work/time.txt"
    status=0
    /usr/bin/time -f '%e %U %S %M' -o "$work/time.txt" "$benchlog" compare "$work/a.db" "$work/b.db" --attribute all > "$work/out.txt" 2>&1 || status=$?
    if [[ $status -gt 1 ]]; then
      echo "compare failed ($status):" >&2
      cat "$work/out.txt" >&2
      exit 1
    fi
    read -r wall user sys peak < <(tail -n 1 "$work/time.txt")
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
    mb=$(awk -v k="$peak" 'BEGIN { printf "%.0f", k / 1024 }')
    label=$([[ $tied == 1 ]] && echo ties || echo none)
    printf '%8d  %-6s  %8s  %8s  %8s\n' "$n" "$label" "$wall" "$cpu" "$mb"
    if [[ $n == 20000 || $n == 100000 ]]; then
      echo "TABLE|compare two ${n}-run planners, 6 attributes, ties: $label, CPU (wall, peak memory)|${cpu} s (${wall} s, ${mb} MB)|-|-"
    fi
    rm -f "$work/a.db" "$work/b.db"
  done
done
