#!/usr/bin/env bash
# Usage: bench/scan_instructions.sh OLD_BENCHLOG NEW_BENCHLOG [BUILD_DIR]     (default: build)
#   Instructions executed (valgrind --tool=callgrind, "Collected" Ir: independent of
#   the load of a shared machine) by `benchlog validate -q` and `benchlog convert
#   --to json|jsonl|csv|log` of the 20 MB, 100,000-run log of validate_benchmark
#   --write-log, old and new side by side with the change in per cent: a change to
#   the row scanner (libformat/detail) must stay within 3 %. Valgrind has no
#   AVX-512, so the validator runs its SSE2 masks here (the masks of CPUs without
#   AVX-512); bench/convert_speed.sh times the real thing. Takes about a minute.
set -euo pipefail

old=${1:?usage: bench/scan_instructions.sh OLD_BENCHLOG NEW_BENCHLOG [BUILD_DIR]}
new=${2:?usage: bench/scan_instructions.sh OLD_BENCHLOG NEW_BENCHLOG [BUILD_DIR]}
build=${3:-build}
command -v valgrind > /dev/null || { echo "needs valgrind (apt-get install valgrind)" >&2; exit 2; }
[[ -x $build/bin/validate_benchmark ]] || { echo "missing $build/bin/validate_benchmark: cmake --build $build --target validate_benchmark" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-scan-instructions-XXXXXX")
trap 'rm -rf "$work"' EXIT
log="$work/big.log"
"$build/bin/validate_benchmark" --write-log="$log" > /dev/null

instructions() {
  rm -f "$work/out"
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 > /dev/null | awk '/Collected/ { print $4 }'
}
printf '%-22s %15s %15s %8s\n' job old new change
for job in "validate -q" "convert json" "convert jsonl" "convert csv" "convert log"; do
  read -r command arg <<< "$job"
  if [[ $command == validate ]]; then args=(validate -q "$log"); else args=(convert "$log" --to "$arg" -o "$work/out"); fi
  a=$(instructions "$old" "${args[@]}")
  b=$(instructions "$new" "${args[@]}")
  printf '%-22s %15s %15s %+7.2f%%\n' "$job" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { print 100 * (b - a) / a }')"
done
