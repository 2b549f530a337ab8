#!/usr/bin/env bash
# Usage: bench/make_many_logs.sh OUT_DIR [COPIES] [CORPUS_DIR]
#   Writes COPIES (default 38) copies of each log of CORPUS_DIR (default
#   ../shared/corpus/public beside the checkout) that ompl_benchmark_statistics
#   reads by default (first line "OMPL version" or "MoveIt! version": 18 logs),
#   as OUT_DIR/cNN__NAME.log, with "-cNN" appended to each copy's "Running on"
#   host line; 38 copies make the 684-log, 43 MB set of issue 16. Prints the
#   number of logs and bytes written.
set -euo pipefail

out=${1:?usage: bench/make_many_logs.sh OUT_DIR [COPIES] [CORPUS_DIR]}
copies=${2:-38}
corpus=${3:-$(cd "$(dirname "$0")/../.." && pwd)/shared/corpus/public}
[[ -d $corpus ]] || { echo "no corpus folder $corpus" >&2; exit 2; }
[[ $copies =~ ^[1-9][0-9]*$ ]] || { echo "COPIES must be a positive number, not '$copies'" >&2; exit 2; }
mkdir -p "$out"

export LC_ALL=C
logs=()
for log in "$corpus"/*.log; do
  case $(head -n 1 "$log") in
    "OMPL version"* | "MoveIt! version"*) logs+=("$log") ;;
  esac
done
(( ${#logs[@]} > 0 )) || { echo "no OMPL or MoveIt 1 logs in $corpus" >&2; exit 2; }

for (( copy = 1; copy <= copies; copy++ )); do
  tag=$(printf 'c%02d' "$copy")
  for log in "${logs[@]}"; do
    # Only the first "Running on" line, every other byte unchanged.
    sed "0,/^Running on .*/s//&-$tag/" "$log" > "$out/${tag}__$(basename "$log")"
  done
done
echo "$(( copies * ${#logs[@]} )) logs, $(cat "$out"/c[0-9]*__*.log | wc -c) bytes in $out"
