#!/usr/bin/env bash
# The A/A false-alarm rate of `benchlog compare`: the same benchlog-produce command run
# twice, one after the other on this machine, compared; every regression or improvement
# is a false alarm (nothing changed but the moment). Repeated REPS times, with the
# default attributes and with --attribute all. Prints each repetition and the totals
# (TABLE lines for run_all.sh); spec/compare.md quotes them.
#
#   bench/compare_aa.sh [BUILD_DIR] [REPS]      (default: build, 10)
set -euo pipefail

build=$(cd "${1:-build}" && pwd)
reps=${2:-10}
benchlog=$build/bin/benchlog
produce=$build/bin/benchlog-produce
for exe in "$benchlog" "$produce"; do
  [[ -x $exe ]] || { echo "no $exe: build the benchlog and benchlog-produce targets" >&2; exit 2; }
done
work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-compare-aa-XXXXXX")
trap 'rm -rf "$work"' EXIT
command=(-p RRTConnect -p RRT -p KPIECE1 -t 0.5 -n 50 -s 7 -q)

echo "A/A: benchlog-produce ${command[*]} twice, then benchlog compare; $reps repetitions; load $(cut -d' ' -f1-3 /proc/loadavg) ($(nproc) cores)"
for ((i = 1; i <= reps; i++)); do
  "$produce" "${command[@]}" -o "$work/a.log"
  "$produce" "${command[@]}" -o "$work/b.log"
  for mode in default all; do
    extra=()
    [[ $mode == all ]] && extra=(--attribute all)
    "$benchlog" compare "$work/a.log" "$work/b.log" --format json "${extra[@]}" > "$work/$mode-$i.json" || [[ $? == 1 ]]
  done
done
/usr/bin/python3 - "$work" "$reps" <<'PY'
import glob, json, os, sys
work, reps = sys.argv[1], int(sys.argv[2])
for mode in ("default", "all"):
    rows = judged = false = calls_with_false = 0
    wall = wall_false = 0
    detail = []
    for i in range(1, reps + 1):
        doc = json.load(open(os.path.join(work, f"{mode}-{i}.json")))
        alarms = []
        for g in doc["groups"]:
            for a in g["attributes"]:
                rows += 1
                if not a["in_family"]:
                    continue
                judged += 1
                clock = a["attribute"] == "time" or a["attribute"].endswith("_time")
                wall += clock
                if a["verdict"] in ("regression", "improvement"):
                    false += 1
                    wall_false += clock
                    alarms.append(f'{g["baseline_planner"]} {a["attribute"]} {a["verdict"]}')
        calls_with_false += bool(alarms)
        print(f"  {mode:7s} repetition {i}: {len(alarms)} false verdicts" + (": " + "; ".join(alarms) if alarms else ""))
    print(f"{mode}: {false} false verdicts of {judged} judged rows ({100 * false / max(judged, 1):.1f} %), "
          f"{calls_with_false} of {reps} calls with one; wall-clock rows {wall_false} of {wall} ({100 * wall_false / max(wall, 1):.1f} %)")
    print(f"TABLE|compare A/A false alarms ({mode} attributes)|{false} of {judged} rows, {calls_with_false} of {reps} calls|-|-")
PY
