#!/bin/sh
# Seed corpus for the fuzzers: the fixture logs (valid and invalid) for fuzz_parse
# and fuzz_sqlite, and their JSON documents (when a benchlog executable is given)
# for fuzz_json.   usage: fuzz/make_corpus.sh CORPUS_DIR [BENCHLOG_EXE]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: make_corpus.sh CORPUS_DIR [BENCHLOG_EXE]}
exe=${2:-}
mkdir -p "$out/log" "$out/json"
for f in "$here"/fixtures/valid/*.log "$here"/fixtures/invalid/*.log; do
   [ -f "$f" ] || continue
   kind=$(basename "$(dirname "$f")")
   cp "$f" "$out/log/$kind-$(basename "$f")"
done
if [ -n "$exe" ]; then
   for f in "$here"/fixtures/valid/*.log; do
      "$exe" convert --to json -o "$out/json/$(basename "$f" .log).json" "$f" >/dev/null 2>&1 || rm -f "$out/json/$(basename "$f" .log).json"
   done
fi
echo "$(ls "$out/log" | wc -l) logs in $out/log, $(ls "$out/json" | wc -l) JSON documents in $out/json"
