#!/usr/bin/env bash
# Usage: bench/convert_speed.sh [BUILD_DIR]     (default: build)
#   `benchlog convert LOG --to csv|jsonl|json -o FILE` of the 20 MB, 100,000-run
#   log of validate_benchmark --write-log (parse, validate and convert in one
#   pass), best of 5 each (on this VM one run can take half as long again as the
#   next, by the vCPU it lands on and the host's load). The previous output is
#   removed before each run: renaming over a 76 MB file costs ~5 ms of system time
#   to free its pages, which is the old file's cost, not the conversion's. Prints MB/s of input by wall-clock and by CPU time
#   (user + system; the target of issue 16 is 500 MB/s of CPU time), after the
#   CPU time of `benchlog validate -q` of the same log (the parse and check each
#   conversion includes), after each conversion the CPU time dd takes to write and
#   sync as many bytes (what the file system costs for the output), and ends with
#   TABLE|job|benchlog|-|- lines for bench/run_all.sh (no other tool converts
#   these logs).
set -euo pipefail

build=${1:-build}
bench="$build/bin/validate_benchmark"
benchlog="$build/bin/benchlog"
for exe in "$bench" "$benchlog"; do
  [[ -x $exe ]] || { echo "missing $exe: cmake --build $build --target validate_benchmark benchlog" >&2; exit 2; }
done

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-convert-speed-XXXXXX")
trap 'rm -rf "$work"' EXIT
log="$work/big.log"
"$bench" --write-log="$log" > /dev/null
bytes=$(stat -c %s "$log")
cat "$log" > /dev/null
mb=$(awk -v b="$bytes" 'BEGIN { printf "%.0f", b / 1e6 }')
echo "log: $mb MB; load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs"

run() {
  local TIMEFORMAT='%3R %3U %3S' status=0
  { time "$@" > "$work/out" 2>&1 || status=$?; } 2> "$work/time"
  (( status == 0 )) || { echo "failed ($status): $*" >&2; tail -3 "$work/out" >&2; exit 1; }
  read -r wall user sys < "$work/time"
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
}
# better TIME BEST: TIME is the first or below BEST.
better() { [[ -z $2 ]] || awk -v t="$1" -v b="$2" 'BEGIN { exit !(t < b) }'; }
rate() { awk -v b="$bytes" -v t="$1" 'BEGIN { if( t <= 0 ) t = 0.001; printf "%.0f", b / 1e6 / t }'; }

# The parse and check that every conversion includes, alone: what is left of
# a conversion's CPU time after it is the writer's (and its output's).
best_cpu=""
for _ in 1 2 3 4 5; do
  run "$benchlog" validate -q "$log"
  if better "$cpu" "$best_cpu"; then best_cpu=$cpu; fi
done
printf '%-30s %8s   %6s        %8s s CPU %6s MB/s   (parse and check alone, best of 5)\n' "benchlog validate -q" "" "" "$best_cpu" "$(rate "$best_cpu")"

table=()
for to in csv jsonl json; do
  best_wall="" best_cpu=""
  for _ in 1 2 3 4 5; do
    rm -f "$work/converted.$to"
    run "$benchlog" convert "$log" --to "$to" -o "$work/converted.$to"
    if better "$wall" "$best_wall"; then best_wall=$wall; fi
    if better "$cpu" "$best_cpu"; then best_cpu=$cpu; fi
  done
  out_bytes=$(stat -c %s "$work/converted.$to")
  out_mb=$(awk -v b="$out_bytes" 'BEGIN { printf "%.0f", b / 1e6 }')
  printf '%-30s %8s s wall %6s MB/s   %8s s CPU %6s MB/s   (%s MB out, best of 5)\n' "benchlog convert --to $to" "$best_wall" "$(rate "$best_wall")" "$best_cpu" "$(rate "$best_cpu")" "$out_mb"
  # What the file system alone costs for that output: as many bytes written by dd in
  # 256 KiB blocks (as benchlog writes) and synced, as benchlog syncs before its rename.
  best_dd=""
  for _ in 1 2 3 4 5; do
    rm -f "$work/zeros"
    run dd if=/dev/zero of="$work/zeros" bs=262144 count=$(( (out_bytes + 262143) / 262144 )) conv=fsync status=none
    if better "$cpu" "$best_dd"; then best_dd=$cpu; fi
  done
  rm -f "$work/zeros"
  printf '%-30s %8s   %6s        %8s s CPU            (writing %s MB of zeros and fsync alone, best of 5)\n' "  dd of the output's size" "" "" "$best_dd" "$out_mb"
  table+=("TABLE|convert one $mb MB log --to $to, CPU|$(rate "$best_cpu") MB/s|-|-")
  rm -f "$work/converted.$to"
done
printf '%s\n' "${table[@]}"
