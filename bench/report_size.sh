#!/usr/bin/env bash
# Usage: bench/report_size.sh [BUILD_DIR] [RUNS_PER_PLANNER]
#   The size of `benchlog report`'s page with the plots' SVG and CSV downloads and with
#   --no-downloads, on the public corpus merged into one database (../shared/corpus/public)
#   and on a campaign database (bench/make_campaign_logs.py: 20 experiments, 10 planners,
#   RUNS_PER_PLANNER runs each, default 5000 = 1,000,000 runs; the same file as
#   bench/serve_bench.sh, kept in WORK=DIR and reused when it is there). For the downloads it
#   prints the bytes of the SVGs and CSVs, and what they take as the report writes them
#   (percent-encoded data: URIs) beside base64, the other way to write a data: URI.
set -euo pipefail

build=$(cd "${1:-build}" && pwd)
runs=${2:-5000}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
benchlog=$build/bin/benchlog
scratch=
if [[ -z ${WORK:-} ]]; then scratch=$(mktemp -d "${TMPDIR:-/tmp}/benchlog-report-size-XXXXXX"); fi
work=${WORK:-$scratch}
mkdir -p "$work"
trap '[[ -n $scratch ]] && rm -rf "$scratch"' EXIT
[[ -x $benchlog ]] || { echo "no $benchlog (cmake --build $build --target benchlog)" >&2; exit 2; }
export LC_ALL=C

corpus=$work/corpus.db
if [[ ! -s $corpus ]]; then
  "$benchlog" merge -q -d "$corpus" "$here"/../../shared/corpus/public/*.log
fi
campaign=$work/campaign-$runs.db
if [[ ! -s $campaign ]]; then
  rm -rf "$work/logs"
  /usr/bin/python3 "$here/make_campaign_logs.py" "$work/logs" --runs "$runs" --planners 10 >&2
  "$benchlog" merge -q -d "$campaign.part" "$work"/logs/*.log
  mv "$campaign.part" "$campaign"
  rm -rf "$work/logs"
fi

measure() {
  local name=$1 db=$2
  local start end
  start=$(date +%s.%N)
  "$benchlog" report "$db" -o "$work/with.html" >/dev/null
  end=$(date +%s.%N)
  "$benchlog" report "$db" -o "$work/without.html" --no-downloads >/dev/null
  /usr/bin/python3 - "$name" "$db" "$work/with.html" "$work/without.html" "$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')" <<'EOF'
import os, re, sys, urllib.parse
name, db, with_path, without_path, seconds = sys.argv[1:]
page = open(with_path, encoding="utf-8").read()
raw = {"svg": 0, "csv": 0}
percent = {"svg": 0, "csv": 0}
base64 = {"svg": 0, "csv": 0}
links = re.findall(r'<a download="[^"]*" href="(data:[^"]*)"', page)
for href in links:
    kind = "svg" if href.startswith("data:image/svg+xml") else "csv"
    payload = href.partition(",")[2]
    data = urllib.parse.unquote_to_bytes(payload)
    raw[kind] += len(data)
    percent[kind] += len(payload)
    base64[kind] += (len(data) + 2) // 3 * 4 + len(";base64")
kib = lambda n: f"{n / 1024:,.0f} KiB"
w, wo = os.path.getsize(with_path), os.path.getsize(without_path)
print(f"{name}: {os.path.getsize(db) / 1048576:,.1f} MiB database; report {kib(wo)} without downloads, {kib(w)} with ({w / wo:.2f}x, {len(links) // 2} plots, written in {seconds} s)")
for kind in ("svg", "csv"):
    print(f"  {kind.upper()}s: {kib(raw[kind])}; as data: URIs percent-encoded {kib(percent[kind])} (the report), base64 {kib(base64[kind])}")
EOF
}

echo "benchlog report, $(date -u '+%Y-%m-%d %H:%M'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
measure "public corpus ($(sqlite3 -readonly "$corpus" 'SELECT count(*) FROM runs') runs)" "$corpus"
measure "campaign ($(sqlite3 -readonly "$campaign" 'SELECT count(*) FROM runs') runs, $(sqlite3 -readonly "$campaign" 'SELECT count(*) FROM progress') progress rows)" "$campaign"
