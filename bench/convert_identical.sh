#!/usr/bin/env bash
# Usage: bench/convert_identical.sh OLD_BENCHLOG NEW_BENCHLOG [BUILD_DIR]
#   Converts every log of fixtures/ and the 20 MB log of validate_benchmark
#   --write-log (from BUILD_DIR, default build) to csv (each table), jsonl and
#   json with both executables and compares the outputs and exit codes byte for
#   byte: a speed-up of the converters must not change what they write. Prints
#   one line per difference and a summary; exit 1 on any difference.
set -euo pipefail

old=${1:?usage: bench/convert_identical.sh OLD_BENCHLOG NEW_BENCHLOG [BUILD_DIR]}
new=${2:?usage: bench/convert_identical.sh OLD_BENCHLOG NEW_BENCHLOG [BUILD_DIR]}
build=${3:-build}
root=$(cd "$(dirname "$0")/.." && pwd)

work=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-convert-identical-XXXXXX")
trap 'rm -rf "$work"' EXIT
"$build/bin/validate_benchmark" --write-log="$work/big.log" > /dev/null

logs=("$work/big.log")
while IFS= read -r -d '' log; do logs+=("$log"); done < <(find "$root/fixtures" -name '*.log' -print0 | sort -z)

compared=0 differ=0
for log in "${logs[@]}"; do
  for target in "csv runs" "csv progress" "csv experiments" "csv planners" jsonl json; do
    read -r to table <<< "$target"
    args=(convert "$log" --to "$to")
    [[ -n ${table:-} ]] && args+=(--table "$table")
    old_status=0 new_status=0
    "$old" "${args[@]}" -o "$work/old.out" > /dev/null 2> "$work/old.err" || old_status=$?
    "$new" "${args[@]}" -o "$work/new.out" > /dev/null 2> "$work/new.err" || new_status=$?
    compared=$(( compared + 1 ))
    [[ -f $work/old.out ]] || : > "$work/old.out"
    [[ -f $work/new.out ]] || : > "$work/new.out"
    if (( old_status != new_status )) || ! cmp -s "$work/old.out" "$work/new.out" || ! cmp -s "$work/old.err" "$work/new.err"; then
      echo "differs: ${log#"$root"/} --to $to ${table:-} (exit $old_status -> $new_status)"
      differ=$(( differ + 1 ))
    fi
    rm -f "$work/old.out" "$work/new.out"
  done
done
echo "$compared conversions of ${#logs[@]} logs compared: $differ differ"
(( differ == 0 ))
