#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   scripts/setup.sh demo   install what is missing, build, then benchmark OMPL planners,
#                           validate the log, merge it into benchlog-demo/benchmark.db and summarise
#   scripts/setup.sh test   install what is missing, build, run the whole test suite (ctest)
# Environment: BUILD_DIR (default build), JOBS (default nproc), CI=true adds -Werror and
# a second, gating test run under AddressSanitizer + UndefinedBehaviorSanitizer
# (SANITIZE=true runs it without CI, SANITIZE=false skips it).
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
    # The suite again under AddressSanitizer + UndefinedBehaviorSanitizer (spec/robustness.md,
    # "Sanitizers"). It gates: a sanitizer report or a failed test fails this script. On by
    # default under CI=true; SANITIZE=true runs it locally, SANITIZE=false skips it.
    if [[ "${SANITIZE:-${CI:-false}}" == "true" ]]; then
      sanitize_build="$root/build-sanitize"
      reports="$sanitize_build/sanitizer-reports"
      echo "== the test suite again under AddressSanitizer + UndefinedBehaviorSanitizer ($sanitize_build)" >&2
      status=0
      rm -f "$sanitize_build/ctest.log"
      configure_and_build "$sanitize_build" -DBENCHLOG_SANITIZE=ON -DBENCHLOG_BUILD_BENCHMARKS=OFF "${werror[@]}" || status=$?
      if ((status == 0)); then
        rm -rf "$reports" && mkdir -p "$reports"
        # A sanitizer exits 1 by default, which a test that expects benchlog to reject its
        # input (exit 1) would take for success: they exit 86 here, and ASan's reports also
        # go to files (UBSan's ignore log_path in GCC's combined runtime). Excluded labels:
        # produce (benchlog-produce runs OMPL's planners on wall-clock budgets), no_sanitize
        # (tests that cannot run instrumented, e.g. the fuzz runs). No leak suppressions needed.
        (cd "$sanitize_build" && ASAN_OPTIONS="detect_leaks=1:exitcode=86:log_path=$reports/asan" \
          UBSAN_OPTIONS="print_stacktrace=1:exitcode=86" \
          ctest --output-on-failure -j "$jobs" --timeout 900 -LE "no_sanitize|produce" > ctest.log 2>&1) || status=$?
        grep -E "\*\*\*|Total Test time|runtime error" "$sanitize_build/ctest.log" | head -50 | sed 's/^/sanitize| /' >&2 || true
        if grep -q "runtime error" "$sanitize_build/ctest.log" && ((status == 0)); then status=1; fi
        if compgen -G "$reports/*" >/dev/null; then
          for report in "$reports"/*; do
            head -n 30 "$report" | sed 's/^/sanitize| /' >&2
          done
          echo "sanitize| $(ls "$reports" | wc -l) sanitizer report(s) in $reports" >&2
          if ((status == 0)); then status=1; fi
        fi
      fi
      summary="$(grep -E "tests passed" "$sanitize_build/ctest.log" 2>/dev/null | tail -n 1 || true)"
      echo "== sanitizer pass: $([[ $status == 0 ]] && echo passed || echo "FAILED (status $status)")${summary:+: $summary}" >&2
      if ((status != 0)); then exit 1; fi
    fi
    ;;
  *)
    echo "usage: scripts/setup.sh demo|test" >&2
    exit 2
    ;;
esac
