#!/usr/bin/env bash
# benchlog export's outputs, byte for byte, against a manifest of SHA-256 sums written by the
# export of main before it streamed (commit 40a4c39, cli merged; the whole database read into
# documents):
# fixtures/db (SQL dumps), ../shared/corpus/public-db and the public corpus merged, each to
# log, json, csv, csv --nonfinite overflow and log --experiment <first>, plus exit codes and
# messages of broken inputs. --to jsonl (new) must equal `convert --to jsonl` of the logs.
#
#   export_identical.sh BENCHLOG SOURCE_DIR SHARED_DIR            compare (exit 1 on a difference)
#   export_identical.sh BENCHLOG SOURCE_DIR SHARED_DIR --write    print the manifest
#
# Cases whose input is absent (no ../shared on a clean clone) are skipped and said so.
set -euo pipefail

benchlog=$(realpath "$1")
source_dir=$(realpath "$2")
shared=$(realpath -m "$3")
write=${4:-}
manifest=$source_dir/tests/database/export_expected.sha256
work=$(mktemp -d "${TMPDIR:-/tmp}/export-identical-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

cases=()
for sql in "$source_dir"/fixtures/db/*.sql; do
  name=fixture-$(basename "$sql" .sql)
  sqlite3 "$name.db" < "$sql"
  cases+=("$name")
done
if [[ -d $shared/corpus/public-db ]]; then
  for db in "$shared"/corpus/public-db/*.db; do
    name=public-$(basename "$db" .db)
    cp "$db" "$name.db"
    cases+=("$name")
  done
  "$benchlog" merge --database merged-corpus.db "$shared"/corpus/public/*.log > /dev/null
  cases+=(merged-corpus)
else
  echo "skipped: $shared/corpus absent" >&2
fi
# Broken inputs: exit codes and messages.
sqlite3 no-runs.db "CREATE TABLE experiments(id INTEGER PRIMARY KEY, name TEXT); CREATE TABLE plannerConfigs(id INTEGER PRIMARY KEY, name TEXT, settings TEXT);"
sqlite3 lost-planner.db < "$source_dir/fixtures/db/ompl-1.x.sql"
sqlite3 lost-planner.db "DELETE FROM plannerConfigs WHERE id = (SELECT max(plannerid) FROM runs);"
echo "not a database" > text.db

sums() {   # case label dir: one line per file
  (cd "$3" && find . -type f | LC_ALL=C sort | while read -r f; do
    echo "$1/$2/${f#./} $(sha256sum < "$f" | cut -d' ' -f1)"
  done)
}
run() {    # case label args...: the outputs' sums, or the exit code and message
  local c=$1 label=$2
  shift 2
  rm -rf out && mkdir out
  local rc=0
  "$benchlog" export "$@" -o out > stdout 2> stderr || rc=$?
  echo "$c/$label rc=$rc stderr=$(sha256sum < stderr | cut -d' ' -f1)"
  sums "$c" "$label" out
}

actual=$work/actual
{
  for c in "${cases[@]}"; do
    run "$c" log "$c.db" --to log
    run "$c" json "$c.db" --to json
    run "$c" csv "$c.db" --to csv
    run "$c" csv-overflow "$c.db" --to csv --nonfinite overflow
    first=$(sqlite3 "$c.db" "SELECT name FROM experiments ORDER BY id LIMIT 1")
    run "$c" log-first "$c.db" --to log --experiment "$first"
  done
  run broken no-runs no-runs.db --to json
  run broken lost-planner lost-planner.db --to csv
  run broken text text.db --to log
  run broken missing missing.db --to log
  run broken no-name fixture-ompl-1.x.db --to log --experiment 'no such experiment'
} > "$actual"

if [[ $write == --write ]]; then
  cat "$actual"
  exit 0
fi

status=0
# Every line of the manifest whose case ran must be there, and no other.
present=$(printf '%s\n' "${cases[@]}" broken)
grep -F -f <(sed 's|$|/|' <<< "$present") "$manifest" | LC_ALL=C sort > expected.sorted || true
LC_ALL=C sort "$actual" > actual.sorted
if ! diff expected.sorted actual.sorted > differences; then
  echo "export outputs differ from tests/database/export_expected.sha256:" >&2
  cat differences >&2
  status=1
fi
echo "$(wc -l < actual.sorted) outputs and exit codes compared for ${#cases[@]} databases"

# --to jsonl: the runs of every experiment, as convert writes the exported logs.
for c in "${cases[@]}"; do
  rm -rf logs jsonl && mkdir logs jsonl
  if ! "$benchlog" export "$c.db" --to log -o logs > /dev/null 2>&1; then
    continue   # an old layout (migrate reads it) or a broken file: compared above
  fi
  "$benchlog" export "$c.db" --to jsonl -o jsonl > /dev/null
  : > expected.jsonl
  for log in $(cd logs && ls | LC_ALL=C sort); do
    "$benchlog" convert "logs/$log" --to jsonl -o one.jsonl > /dev/null
    cat one.jsonl >> expected.jsonl
  done
  # experimentid (where the writers carry it) is the database's id in export, 1 in each convert.
  if ! cmp -s <(sed -E 's/"experimentid":[0-9]+,//' expected.jsonl) <(sed -E 's/"experimentid":[0-9]+,//' jsonl/runs.jsonl); then
    echo "$c: export --to jsonl differs from convert --to jsonl of the exported logs" >&2
    status=1
  fi
done
echo "jsonl compared for ${#cases[@]} databases"
exit $status
