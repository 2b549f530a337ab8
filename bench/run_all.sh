#!/usr/bin/env bash
# Every side-by-side benchmark in one run, and the README's speed table from their output.
#
#   bench/run_all.sh [BUILD_DIR]      (default: build; a Release or RelWithDebInfo tree with the
#                                      benchmarks built: cmake --build BUILD_DIR)
#
# Each script below ends with lines `TABLE|job|benchlog|reference|ratio` (reference and ratio are
# `-` where no other tool does the job); this script runs them one after another on the same
# machine, keeps their full output in $OUT (default: a temporary folder, printed), and prints one
# Markdown table with the date, the machine and the load average before and after. The README's
# "Speed" table is this output, pasted; a figure the table does not print does not belong there.
set -euo pipefail

build=$(cd "${1:-build}" && pwd)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=${OUT:-$(mktemp -d "${TMPDIR:-/tmp}/benchlog-run-all-XXXXXX")}
mkdir -p "$out"

# script (relative to bench/) and its arguments; a script that is missing is reported, not skipped
# silently.
benchmarks=(
  "validate_vs_reference.sh $build"
  "convert_speed.sh $build"
  "validate_many.sh $build"
  "merge_many_vs_reference.sh $build"
  "merge_big_vs_reference.sh $build"
  "python_read_speed.sh $build"
  "compare_scaling.sh $build"
  "compare_aa.sh $build"
  "export_memory.sh $build"
  "serve_bench.sh $build"
)

load() { cut -d' ' -f1-3 /proc/loadavg; }
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
memory=$(awk '/^MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo)
load_before=$(load)
started=$(date -u '+%Y-%m-%d %H:%M UTC')

rows=()
missing=()
failed=()
for entry in "${benchmarks[@]}"; do
  read -r -a words <<< "$entry"
  script=${words[0]}
  if [[ ! -f $here/$script ]]; then
    missing+=("$script")
    continue
  fi
  log="$out/${script%.sh}.log"
  echo "== $script" >&2
  if ! bash "$here/$script" "${words[@]:1}" > "$log" 2> "$out/${script%.sh}.err"; then
    failed+=("$script")
  fi
  while IFS='|' read -r _ job ours theirs ratio; do
    rows+=("| $job | $ours | $theirs | $ratio | \`bench/$script\` |")
  done < <(grep '^TABLE|' "$log" || true)
done

echo
echo "Measured $started by \`bench/run_all.sh\` on $(nproc) cores ($cpu, $memory), load average $load_before before and $(load) after."
echo
echo "| job | benchlog | ompl_benchmark_statistics | ratio | script |"
echo "|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "Full output: $out" >&2
if ((${#missing[@]} > 0)); then echo "not found: ${missing[*]}" >&2; fi
if ((${#failed[@]} > 0)); then
  echo "failed (see $out/*.err): ${failed[*]}" >&2
  exit 1
fi
