#!/usr/bin/env bash
# Every side-by-side benchmark in one run, and the README's speed table from their output.
#
#   bench/run_all.sh [BUILD_DIR] [--old OLD_BUILD_DIR]
#       BUILD_DIR: default build; a Release or RelWithDebInfo tree with the benchmarks built
#       (cmake --build BUILD_DIR). --old: also run every script against another build (e.g.
#       the tree before a round of issues: git worktree add /work/old bdec97b, built in
#       /work/old-build), right after this build's run, and print both figures and their ratio
#       (this / old, per number of the figure) in each row. ONLY="read_speed.sh ...": only those.
#
# Each script below ends with lines `TABLE|job|benchlog|reference|ratio` (reference and ratio are
# `-` where no other tool does the job); this script runs them one after another on the same
# machine, keeps their full output in $OUT (default: a temporary folder, printed), and prints one
# Markdown table with the date, the machine and the load average before and after. The README's
# "Speed" table is this output, pasted; a figure the table does not print does not belong there.
set -euo pipefail

build=$(cd "${1:-build}" && pwd)
old_build=""
if [[ ${2:-} == --old ]]; then
  old_build=$(cd "${3:?--old needs a build directory}" && pwd)
fi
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
  "read_speed.sh $build"
  "serve_bench.sh $build"
)

load() { cut -d' ' -f1-3 /proc/loadavg; }
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
memory=$(awk '/^MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo)
load_before=$(load)
started=$(date -u '+%Y-%m-%d %H:%M UTC')

# Rows of NEW and OLD (TABLE lines) matched by job: job, new figure, old figure, and the ratio
# new / old of each number of the figure ("3.1 s, 20 MB" against "6.2 s, 40 MB": 0.50 / 0.50).
paired() {
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import re, sys
def rows(path):
    out = {}
    for line in open(path, errors="replace"):
        if line.startswith("TABLE|"):
            parts = line.rstrip("\n").split("|")
            out.setdefault(parts[1], parts[2] if len(parts) > 2 else "")
    return out
new, old = rows(sys.argv[1]), rows(sys.argv[2])
number = re.compile(r"[0-9][0-9,]*(?:\.[0-9]+)?")
def numbers(figure):   # one entry per number of the figure, None for a "-" part
    out = []
    for part in re.split(r" / |, ", figure):
        found = number.findall(part)
        out += [float(x.replace(",", "")) for x in found] if found else [None]
    return out
for job, ours in new.items():
    theirs = old.get(job, "-")
    a, b = numbers(ours), numbers(theirs)
    ratio = " / ".join(f"{x / y:.2f}" if x is not None and y else "-" for x, y in zip(a, b)) if len(a) == len(b) and any(a) else "-"
    print(f"{job}\t{ours}\t{theirs}\t{ratio}")
EOF
}

rows=()
missing=()
failed=()
for entry in "${benchmarks[@]}"; do
  read -r -a words <<< "$entry"
  script=${words[0]}
  # ONLY="a.sh b.sh": just those scripts (a quick check of this script, or of one row).
  if [[ -n ${ONLY:-} && " $ONLY " != *" $script "* ]]; then
    continue
  fi
  if [[ ! -f $here/$script ]]; then
    missing+=("$script")
    continue
  fi
  log="$out/${script%.sh}.log"
  echo "== $script" >&2
  if ! bash "$here/$script" "${words[@]:1}" > "$log" 2> "$out/${script%.sh}.err"; then
    failed+=("$script")
  fi
  if [[ -z $old_build ]]; then
    while IFS='|' read -r _ job ours theirs ratio; do
      rows+=("| $job | $ours | $theirs | $ratio | \`bench/$script\` |")
    done < <(grep '^TABLE|' "$log" || true)
    continue
  fi
  # The same script with the old build in place of this one.
  old_args=("${words[@]:1}")
  old_args=("${old_args[@]/#$build/$old_build}")
  old_log="$out/${script%.sh}.old.log"
  echo "== $script (old build)" >&2
  if ! bash "$here/$script" "${old_args[@]}" > "$old_log" 2> "$out/${script%.sh}.old.err"; then
    failed+=("$script (old build)")
  fi
  while IFS=$'\t' read -r job ours theirs ratio; do
    rows+=("| $job | $ours | $theirs | $ratio | \`bench/$script\` |")
  done < <(paired "$log" "$old_log")
done

echo
echo "Measured $started by \`bench/run_all.sh\` on $(nproc) cores ($cpu, $memory), load average $load_before before and $(load) after."
echo
if [[ -n $old_build ]]; then
  echo "Each row: this build ($build) and the old build ($old_build), the same script run right after."
  echo
  echo "| job | benchlog | old benchlog | ratio (this / old) | script |"
else
  echo "| job | benchlog | ompl_benchmark_statistics | ratio | script |"
fi
echo "|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "Full output: $out" >&2
if ((${#missing[@]} > 0)); then echo "not found: ${missing[*]}" >&2; fi
if ((${#failed[@]} > 0)); then
  echo "failed (see $out/*.err): ${failed[*]}" >&2
  exit 1
fi
