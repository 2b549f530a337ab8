#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   scripts/setup.sh demo   install what is missing, build, then benchmark OMPL planners,
#                           validate the log, merge it into benchlog-demo/benchmark.db and summarise
#   scripts/setup.sh test   install what is missing, build, run the whole test suite (ctest)
# Environment: BUILD_DIR (default build), JOBS (default nproc), CI=true adds -Werror and
# a second test run under AddressSanitizer + UndefinedBehaviorSanitizer.
# CI=true or FUZZ=true: a short fuzzing run (FUZZ_SECONDS per fuzzer, default 60) that fails on a crash.
set -euo pipefail

mode="${1:-demo}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
jobs="${JOBS:-$(nproc)}"

# Debian packages, and why: see README.md "Dependencies".
packages=(
  cmake g++ make pkg-config git ca-certificates python3
  tao-pegtl-dev libsqlite3-dev sqlite3 nlohmann-json3-dev libfmt-dev libcli11-dev
  libompl-dev ompl-demos
  libgtest-dev libgmock-dev libbenchmark-dev
  libpq-dev postgresql
  clang libclang-rt-14-dev
  python3-jsonschema python3-pandas chromium
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    return
  fi
  echo "setup: installing ${missing[*]}" >&2
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure_and_build() {
  local dir="$1"; shift
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

werror=()
if [[ "${CI:-}" == "true" ]]; then werror=(-DBENCHLOG_WERROR=ON); fi

install_missing
case "$mode" in
  demo)
    configure_and_build "$build" -DBENCHLOG_BUILD_TESTS=OFF -DBENCHLOG_BUILD_BENCHMARKS=OFF
    out="$root/benchlog-demo"
    mkdir -p "$out"
    echo "== benchmarking OMPL planners (benchlog-produce, default problem)" >&2
    "$build/bin/benchlog-produce" -o "$out/benchmark.log"
    echo "== validating $out/benchmark.log" >&2
    "$build/bin/benchlog" validate "$out/benchmark.log"
    echo "== merging into $out/benchmark.db" >&2
    "$build/bin/benchlog" merge -d "$out/benchmark.db" "$out/benchmark.log"
    echo "== summary" >&2
    "$build/bin/benchlog" info "$out/benchmark.db"
    if "$build/bin/benchlog" report "$out/benchmark.db" -o "$out/report.html" 2>/dev/null; then
      echo "report: $out/report.html" >&2
    fi
    ;;
  test)
    configure_and_build "$build" "${werror[@]}"
    (cd "$build" && ctest --output-on-failure -j "$jobs" --timeout 600)
    if [[ "${CI:-}" == "true" || "${FUZZ:-}" == "true" ]]; then
      # A short fuzzing run (fuzz/README.md): each libFuzzer target FUZZ_SECONDS (default
      # 60) on the seed corpus, with clang; a crash, a leak or a timeout fails the run.
      # Only the fuzz targets and the libraries they test are built (the seeds' JSON
      # comes from the benchlog just built).
      fuzz_build="$root/build-fuzz-ci"
      echo "== fuzzing: fuzz_parse, fuzz_json, fuzz_sqlite, ${FUZZ_SECONDS:-60} s each ($fuzz_build)" >&2
      cmake -S "$root" -B "$fuzz_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBENCHLOG_FUZZ=ON \
        -DCMAKE_CXX_COMPILER=clang++ -DBENCHLOG_BUILD_TESTS=OFF -DBENCHLOG_BUILD_BENCHMARKS=OFF >/dev/null
      cmake --build "$fuzz_build" -j "$jobs" --target fuzz_parse fuzz_json fuzz_sqlite >/dev/null
      "$root/fuzz/make_corpus.sh" "$fuzz_build/corpus" "$build/bin/benchlog" >&2
      for fuzzer in parse json sqlite; do
        seeds="$fuzz_build/corpus/log"
        if [[ $fuzzer == json ]]; then seeds="$fuzz_build/corpus/json"; fi
        mkdir -p "$fuzz_build/corpus/new-$fuzzer" "$fuzz_build/crashes"
        if ! "$fuzz_build/bin/fuzz_$fuzzer" -max_total_time="${FUZZ_SECONDS:-60}" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
          -print_final_stats=1 -artifact_prefix="$fuzz_build/crashes/$fuzzer-" \
          "$fuzz_build/corpus/new-$fuzzer" "$seeds" > "$fuzz_build/fuzz_$fuzzer.log" 2>&1; then
          tail -n 60 "$fuzz_build/fuzz_$fuzzer.log" | sed 's/^/fuzz| /' >&2
          echo "== fuzzing: fuzz_$fuzzer FAILED, reproducer in $fuzz_build/crashes/ (replay: $fuzz_build/bin/fuzz_$fuzzer FILE)" >&2
          exit 1
        fi
        echo "== fuzzing: fuzz_$fuzzer passed: $(grep -E '^stat::number_of_executed_units' "$fuzz_build/fuzz_$fuzzer.log" | sed 's/.*: *//') executions, $(grep -oE 'cov: [0-9]+' "$fuzz_build/fuzz_$fuzzer.log" | tail -n 1)" >&2
      done
    fi
    if [[ "${CI:-}" == "true" || "${SANITIZE:-}" == "true" ]]; then
      # Informational until a session has seen it pass: its result is printed, it
      # does not decide CI (spec/robustness.md). SANITIZE_GATES=true makes it decide.
      echo "== the test suite again under AddressSanitizer + UndefinedBehaviorSanitizer" >&2
      status=0
      configure_and_build "$root/build-sanitize" -DBENCHLOG_SANITIZE=ON -DBENCHLOG_BUILD_BENCHMARKS=OFF || status=$?
      if ((status == 0)); then
        (cd "$root/build-sanitize" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
          ctest --output-on-failure -j "$jobs" --timeout 900 -LE "no_sanitize|produce" > ctest.log 2>&1) || status=$?
        # Prefixed, so that the gating run's summary above stays the last word.
        grep -E "tests passed|tests failed|\*\*\*|ERROR: (Address|Undefined|Leak)Sanitizer|runtime error" "$root/build-sanitize/ctest.log" | head -50 | sed 's/^/sanitize| /' >&2 || true
      fi
      echo "== sanitizer pass: $([[ $status == 0 ]] && echo passed || echo "FAILED (status $status)")" >&2
      if [[ "${SANITIZE_GATES:-}" == "true" ]]; then exit "$status"; fi
    fi
    ;;
  *)
    echo "usage: scripts/setup.sh demo|test" >&2
    exit 2
    ;;
esac
