#!/usr/bin/env bash
# Usage: bench/serve_bench.sh [BUILD_DIR] [RUNS_PER_PLANNER]
#   Makes a campaign database (bench/make_campaign_logs.py: 20 experiments with parameters,
#   10 planners, RUNS_PER_PLANNER runs each, default 5000 = 1,000,000 runs, 3 progress rows per
#   run) with `benchlog merge`, then measures `benchlog serve` on it in one run:
#   - start-up: from the exec until GET / answers (best of 3 starts);
#   - latency of each plot request, p50 and p95, with 1 and with 8 concurrent clients (Debian's
#     wrk, a Lua script rotating through 5 states of every problem, DURATION s each, default 5);
#   - peak memory (VmHWM of /proc/PID/status) against the database file's size.
#   Prints a table, the targets (first page within 1 s, p95 < 100 ms at 8 clients, memory < 2x
#   the file) and `TABLE|job|benchlog|-|-` lines for bench/run_all.sh. With WORK=DIR the database
#   is kept there and reused by the next run of the same size; without, a temporary folder is
#   used and removed.
set -euo pipefail

build=$(cd "${1:-build}" && pwd)
runs=${2:-5000}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
benchlog=$build/bin/benchlog
duration=${DURATION:-5}
scratch=
if [[ -z ${WORK:-} ]]; then scratch=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-serve-bench-XXXXXX"); fi
work=${WORK:-$scratch}
mkdir -p "$work"
[[ -x $benchlog ]] || { echo "no $benchlog (cmake --build $build --target benchlog)" >&2; exit 2; }
command -v wrk >/dev/null || { echo "wrk is not installed (apt-get install wrk)" >&2; exit 2; }
command -v curl >/dev/null || { echo "curl is not installed" >&2; exit 2; }
export LC_ALL=C

db=$work/campaign-$runs.db
if [[ ! -s $db ]]; then
  rm -rf "$work/logs"
  /usr/bin/python3 "$here/make_campaign_logs.py" "$work/logs" --runs "$runs" --planners 10 >&2
  start=$(date +%s.%N)
  "$benchlog" merge -q -d "$db.part" "$work"/logs/*.log
  mv "$db.part" "$db"
  echo "merged in $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s" >&2
  rm -rf "$work/logs"
fi
db_bytes=$(stat -c %s "$db")
db_runs=$(sqlite3 -readonly "$db" 'SELECT count(*) FROM runs')
db_progress=$(sqlite3 -readonly "$db" 'SELECT count(*) FROM progress')
db_experiments=$(sqlite3 -readonly "$db" 'SELECT count(*) FROM experiments')

port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
url=http://127.0.0.1:$port
pid=
stop() { if [[ -n $pid ]]; then kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; pid=; fi; }
# The database (200+ MB) is kept only in a WORK folder given by the caller.
finish() { stop; if [[ -n $scratch ]]; then rm -rf "$scratch"; fi; }
trap finish EXIT

# Start-up: best of 3 (the first start also warms the page cache for the later two).
startup=
for _ in 1 2 3; do
  t0=$(date +%s%N)
  "$benchlog" serve "$db" --port "$port" > "$work/serve.log" 2>&1 &
  pid=$!
  until curl -sf -o /dev/null "$url/"; do
    kill -0 "$pid" 2>/dev/null || { cat "$work/serve.log" >&2; exit 3; }
    sleep 0.005
  done
  ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  if [[ -z $startup || $ms -lt $startup ]]; then startup=$ms; fi
  stop
done

"$benchlog" serve "$db" --port "$port" > "$work/serve.log" 2>&1 &
pid=$!
until curl -sf -o /dev/null "$url/"; do sleep 0.01; done
curl -sf "$url/api/info" > "$work/info.json"

# One URL list per plot kind: every problem, its newest version, the first numeric attribute.
/usr/bin/python3 - "$work" <<'EOF'
import json, sys, urllib.parse
work = sys.argv[1]
info = json.load(open(f"{work}/info.json"))
versions = info["versions"]
progress = [p if isinstance(p, str) else p["name"] for p in info.get("progress_attributes", [])]
names = [a["name"] for a in info["attributes"]]
twins = [n for n in names if ("simplified_" + n) in names or ("simplified " + n) in names]
kinds = {"performance": "time", "cdf": "time", "simplification": twins[0] if twins else "time", "progress": progress[0] if progress else "time",
         "regression": "time", "missing": "time", "summary": "time", "compare": "time"}
# Per problem five states (all planners, three planners, a parameter's value, its values as
# panels, log scale), so that the rotation is not one cached answer.
planners = ",".join(p["label"] for p in info["planners"][:3])
param = info["experiment_parameters"][0] if info["experiment_parameters"] else None
variants = [{}, {"planners": planners}, {"log": "1"}]
if param:
    variants += [{"e." + param["name"]: param["values"][0]}, {"e." + param["name"]: "*separate"}]
for kind, attribute in kinds.items():
    urls = []
    for p, v in ((p, v) for v in variants for p in info["problems"]):
        q = {"problem": p["label"], "attribute": attribute, **v}
        if kind == "compare" and len(versions) >= 2:
            q.update(baseline="version:" + versions[-2], candidate="version:" + versions[-1])
        fmt = "html" if kind in ("missing", "summary", "compare") else "svg"
        urls.append(f"/api/plot/{kind}.{fmt}?" + urllib.parse.urlencode(q, quote_via=urllib.parse.quote))
    with open(f"{work}/{kind}.lua", "w") as f:
        f.write("local urls = {" + ",".join(json.dumps(u) for u in urls) + "}\n" + """
local i = 0
request = function()
  i = i % #urls + 1
  return wrk.format("GET", urls[i])
end
done = function(summary, latency, requests)
  io.stderr:write(string.format("RESULT %d %d %.1f %.1f %d\\n", summary.requests, summary.errors.status + summary.errors.connect + summary.errors.read + summary.errors.timeout,
    latency:percentile(50) / 1000, latency:percentile(95) / 1000, latency.max / 1000))
end
""")
EOF

less() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }   # decimal a < b
rows=()
worst95=0
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for kind in performance cdf simplification progress regression missing summary compare; do
  # The first request of each kind, alone (a cold cache for that kind).
  first=$(curl -s -o /dev/null -w '%{http_code} %{time_total}' "$url$(sed -n 's/^local urls = {"\([^"]*\)".*/\1/p' "$work/$kind.lua")")
  line="| $kind | ${first#* } s (HTTP ${first%% *})"
  for clients in 1 8; do
    threads=$(( clients < 2 ? 1 : 2 ))
    wrk -t"$threads" -c"$clients" -d"${duration}s" --timeout 10s -s "$work/$kind.lua" "$url" > "$work/wrk-$kind-$clients.txt" 2> "$work/wrk-$kind-$clients.err" || true
    read -r _ requests errors p50 p95 max < <(grep '^RESULT' "$work/wrk-$kind-$clients.err" || echo "RESULT 0 0 0 0 0")
    line="$line | $p50 | $p95 | $(( requests / duration )) req/s, $errors errors"
    if [[ $clients == 8 ]] && less "$worst95" "$p95"; then worst95=$p95; fi
  done
  rows+=("$line |")
done
hwm_kb=$(awk '/^VmHWM/ { print $2 }' "/proc/$pid/status")
stop

mb() { awk -v x="$1" 'BEGIN { printf "%.1f", x / 1048576 }'; }
ratio=$(awk -v a="$hwm_kb" -v b="$db_bytes" 'BEGIN { printf "%.2f", a * 1024 / b }')
echo "benchlog serve on $db_runs runs, $db_progress progress rows, $db_experiments experiments: $(mb "$db_bytes") MiB SQLite file"
echo "load average $load_before before the latency runs, $(cut -d' ' -f1-3 /proc/loadavg) after; $(nproc) cores; wrk ${duration} s per cell"
echo
echo "| plot | first request | p50 1 client (ms) | p95 1 client (ms) | 1 client | p50 8 clients (ms) | p95 8 clients (ms) | 8 clients |"
echo "|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "start-up until the first page: $startup ms (target < 1000 ms: $( (( startup < 1000 )) && echo met || echo MISSED))"
echo "worst p95 at 8 clients: $worst95 ms (target < 100 ms: $(less "$worst95" 100 && echo met || echo MISSED))"
echo "peak memory (VmHWM): $(mb $((hwm_kb * 1024))) MiB = ${ratio}x the database file (target < 2x: $(less "$ratio" 2 && echo met || echo MISSED))"
echo "TABLE|serve: start-up until the first page ($db_runs runs)|$startup ms|-|-"
echo "TABLE|serve: worst plot p95 at 8 clients|$worst95 ms|-|-"
echo "TABLE|serve: peak memory / database file|${ratio}x ($(mb $((hwm_kb * 1024))) MiB / $(mb "$db_bytes") MiB)|-|-"
