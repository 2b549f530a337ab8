#!/bin/sh
# The full power-cut sweep (spec/robustness.md, "Power cuts"): every crash point of
# every operation in every mode (drop, keep, torn), and 20 PostgreSQL server crashes,
# where ctest's label durability runs a sample seeded by the date.
#   tests/durability/full_sweep.sh [BUILD_DIR] [SEED]
# Prints each operation's line ("... N crash points ...: every check held") and the
# total; exit 0 when every check held. Takes about 12 minutes on 2 shared cores.
set -eu
build="${1:-build}"
seed="${2:-$(date -u +%Y%m%d)}"
export BENCHLOG_DURABILITY_FULL=1 BENCHLOG_DURABILITY_SEED="$seed"
status=0
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
for suite in durability_sqlite_test durability_files_test durability_postgres_test; do
  if [ -x "$build/bin/$suite" ]; then
    "$build/bin/$suite" >"$log" 2>&1 || status=1
    grep -E '^\[durability\]|Failure|FAILED' "$log" || true
  fi
done
echo "full sweep, seed $seed, $(date -u '+%Y-%m-%d %H:%M UTC'), load $(cut -d' ' -f1-3 /proc/loadavg): $([ $status -eq 0 ] && echo 'every check held' || echo 'FAILURES')"
exit $status
