#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   scripts/setup.sh demo   install what the main job needs, build the tools, then benchmark OMPL
#                           planners, validate the log, merge it into benchlog-demo/benchmark.db
#                           and summarise
#   scripts/setup.sh test   install what the tests need, build everything, run the whole test suite
# Environment: BUILD_DIR (default build), JOBS (default nproc), CI=true adds -Werror, a short
# fuzzing run and a second, gating test run under AddressSanitizer + UndefinedBehaviorSanitizer
# (SANITIZE=true runs it without CI, SANITIZE=false skips it; FUZZ=true/false likewise for fuzzing,
# FUZZ_SECONDS per fuzzer, default 60). Every phase is timed; the summary is printed at the end.
set -euo pipefail

mode="${1:-demo}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
jobs="${JOBS:-$(nproc)}"

# Debian packages, and why: see README.md "Dependencies". The demo gets only what building the
# tools and running the main job needs; the tests add the reference script, the test frameworks,
# the readers they check exports with, the PostgreSQL server, clang for fuzzing and Chromium.
demo_packages=(
  cmake g++ make pkg-config ca-certificates
  tao-pegtl-dev libsqlite3-dev nlohmann-json3-dev libfmt-dev libcli11-dev libompl-dev
  python3 python3-dev pybind11-dev python3-numpy python3-pandas
  libcpp-httplib-dev librsvg2-dev libcairo2-dev fonts-dejavu-core
)
test_packages=(
  "${demo_packages[@]}" git sqlite3 ompl-demos
  libgtest-dev libgmock-dev libbenchmark-dev
  libpq-dev postgresql
  clang libclang-rt-14-dev
  python3 python3-dev pybind11-dev python3-numpy python3-pandas python3-pytest python3-scipy
  python3-matplotlib python3-jsonschema dpkg-dev file strace
  r-base-core r-cran-readr r-cran-dbi r-cran-rsqlite r-cran-dplyr r-cran-ggplot2 r-cran-survival
  nodejs chromium poppler-utils wrk
)

# Phase timing: each phase's wall time is kept and the table is printed when the script ends,
# whether it succeeds or fails.
phase_names=()
phase_seconds=()
phase_name=""
phase_start=0
begin_phase() {
  end_phase
  phase_name="$1"
  phase_start=$SECONDS
  echo "== $phase_name" >&2
}
end_phase() {
  if [[ -n $phase_name ]]; then
    phase_names+=("$phase_name")
    phase_seconds+=($((SECONDS - phase_start)))
    phase_name=""
  fi
}
print_timings() {
  local status=$?
  end_phase
  if ((${#phase_names[@]} > 0)); then
    echo "== timing ($mode, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg))" >&2
    local i
    for i in "${!phase_names[@]}"; do
      printf '   %-58s %3d:%02d\n' "${phase_names[$i]}" $((phase_seconds[i] / 60)) $((phase_seconds[i] % 60)) >&2
    done
    printf '   %-58s %3d:%02d\n' "total" $((SECONDS / 60)) $((SECONDS % 60)) >&2
  fi
  exit $status
}
trap print_timings EXIT

install_missing() {
  local missing=()
  for p in "$@"; do
    # A Node.js with npm from elsewhere (nodesource, nvm) will do; Debian's needs its npm too.
    if [[ $p == nodejs ]] && command -v node >/dev/null && command -v npm >/dev/null; then continue; fi
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
      if [[ $p == nodejs ]]; then missing+=(npm); fi
    fi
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
  local targets=()
  while (($# > 0)) && [[ $1 != -- ]]; do targets+=("$1"); shift; done
  shift || true
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  if ((${#targets[@]} > 0)); then
    cmake --build "$dir" -j "$jobs" --target "${targets[@]}"
  else
    cmake --build "$dir" -j "$jobs"
  fi
}

werror=()
if [[ "${CI:-}" == "true" ]]; then werror=(-DBENCHLOG_WERROR=ON); fi
# Line tables only (-g1): enough for backtraces and sanitizer reports, and a third cheaper to
# compile than full debug information (libformat/src/parser.cpp: 6.9 s instead of 9.8 s of CPU).
# The sanitizer tree is built at -O1, as the sanitizers' own documentation suggests: under
# ASan+UBSan the same file takes 15 s instead of 38 s at -O2 -g.
optimised=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG")
sanitized=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG")

fuzz() {
  # A short fuzzing run (fuzz/README.md): each libFuzzer target FUZZ_SECONDS (default 60) on
  # the seed corpus, with clang; a crash, a leak or a timeout fails the run. Only the fuzz
  # targets and the libraries they test are built (the seeds' JSON comes from the benchlog
  # just built).
  local fuzz_build="$root/build-fuzz-ci"
  begin_phase "fuzz build (clang, fuzz targets only)"
  cmake -S "$root" -B "$fuzz_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${optimised[@]}" -DBENCHLOG_FUZZ=ON \
    -DCMAKE_CXX_COMPILER=clang++ -DBENCHLOG_BUILD_TESTS=OFF -DBENCHLOG_BUILD_BENCHMARKS=OFF \
    -DBENCHLOG_PRODUCE=OFF -DBENCHLOG_PYTHON=OFF >/dev/null
  cmake --build "$fuzz_build" -j "$jobs" --target fuzz_parse fuzz_json fuzz_sqlite >/dev/null
  "$root/fuzz/make_corpus.sh" "$fuzz_build/corpus" "$build/bin/benchlog" >&2
  # A fuzzer is one process on one core: two run side by side, then the third, each for its
  # full FUZZ_SECONDS on a core of its own.
  begin_phase "fuzzing: parse + json, then sqlite, ${FUZZ_SECONDS:-60} s each"
  mkdir -p "$fuzz_build/crashes"
  run_fuzzer parse "$fuzz_build" & local parse=$!
  run_fuzzer json "$fuzz_build" & local json=$!
  local status=0
  wait "$parse" || status=1
  wait "$json" || status=1
  ((status == 0)) || exit 1
  run_fuzzer sqlite "$fuzz_build" || exit 1
}

run_fuzzer() {
  local fuzzer="$1" fuzz_build="$2"
  local seeds="$fuzz_build/corpus/log"
  if [[ $fuzzer == json ]]; then seeds="$fuzz_build/corpus/json"; fi
  mkdir -p "$fuzz_build/corpus/new-$fuzzer"
  if ! "$fuzz_build/bin/fuzz_$fuzzer" -max_total_time="${FUZZ_SECONDS:-60}" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$fuzz_build/crashes/$fuzzer-" \
    "$fuzz_build/corpus/new-$fuzzer" "$seeds" > "$fuzz_build/fuzz_$fuzzer.log" 2>&1; then
    tail -n 60 "$fuzz_build/fuzz_$fuzzer.log" | sed 's/^/fuzz| /' >&2
    echo "== fuzzing: fuzz_$fuzzer FAILED, reproducer in $fuzz_build/crashes/ (replay: $fuzz_build/bin/fuzz_$fuzzer FILE)" >&2
    return 1
  fi
  echo "== fuzzing: fuzz_$fuzzer passed: $(grep -E '^stat::number_of_executed_units' "$fuzz_build/fuzz_$fuzzer.log" | sed 's/.*: *//') executions, $(grep -oE 'cov: [0-9]+' "$fuzz_build/fuzz_$fuzzer.log" | tail -n 1)" >&2
}

sanitize() {
  # The suite again under AddressSanitizer + UndefinedBehaviorSanitizer (spec/robustness.md,
  # "Sanitizers"). It gates: a sanitizer report or a failed test fails this script.
  # The tree leaves out what its tests do not run: benchlog-produce (the produce label runs
  # OMPL's planners on wall-clock budgets and is excluded), the benchmarks and the Python
  # module (an extension loaded into Debian's python3 would need the ASan runtime preloaded).
  local sanitize_build="$root/build-sanitize"
  local reports="$sanitize_build/sanitizer-reports"
  local status=0
  begin_phase "sanitizer build (ASan+UBSan, build-sanitize)"
  rm -f "$sanitize_build/ctest.log"
  configure_and_build "$sanitize_build" -- "${sanitized[@]}" -DBENCHLOG_SANITIZE=ON -DBENCHLOG_BUILD_BENCHMARKS=OFF \
    -DBENCHLOG_PRODUCE=OFF -DBENCHLOG_PYTHON=OFF "${werror[@]}" || status=$?
  if ((status == 0)); then
    begin_phase "sanitizer tests"
    rm -rf "$reports" && mkdir -p "$reports"
    # A sanitizer exits 1 by default, which a test that expects benchlog to reject its
    # input (exit 1) would take for success: they exit 86 here, and ASan's reports also
    # go to files (UBSan's ignore log_path in GCC's combined runtime). Excluded labels:
    # produce (benchlog-produce runs OMPL's planners on wall-clock budgets), no_sanitize
    # (tests that cannot run instrumented, e.g. the fuzz runs), readers (their time goes to
    # pandas, polars, DuckDB and R; the exports they read are made by the convert, export and
    # merge code that the convert and database suites run instrumented on the same fixtures).
    # No leak suppressions needed.
    (cd "$sanitize_build" && ASAN_OPTIONS="detect_leaks=1:exitcode=86:log_path=$reports/asan" \
      UBSAN_OPTIONS="print_stacktrace=1:exitcode=86" \
      ctest --output-on-failure -j "$jobs" --timeout 900 -LE "no_sanitize|produce|readers" > ctest.log 2>&1) || status=$?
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
  local summary
  summary="$(grep -E "tests passed" "$sanitize_build/ctest.log" 2>/dev/null | tail -n 1 || true)"
  echo "== sanitizer pass: $([[ $status == 0 ]] && echo passed || echo "FAILED (status $status)")${summary:+: $summary}" >&2
  if ((status != 0)); then exit 1; fi
}

case "$mode" in
  demo)
    begin_phase "install Debian packages (demo)"
    install_missing "${demo_packages[@]}"
    begin_phase "build benchlog, benchlog-produce and the Python module"
    configure_and_build "$build" benchlog benchlog-produce -- "${optimised[@]}" -DBENCHLOG_BUILD_TESTS=OFF -DBENCHLOG_BUILD_BENCHMARKS=OFF
    python_module=false
    if grep -q '^BENCHLOG_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
      cmake --build "$build" -j "$jobs" --target benchlog_python benchlog_python_package
      python_module=true
    fi
    out="$root/benchlog-demo"
    mkdir -p "$out"
    begin_phase "benchmark OMPL planners (benchlog-produce)"
    "$build/bin/benchlog-produce" -o "$out/benchmark.log"
    begin_phase "validate benchlog-demo/benchmark.log"
    "$build/bin/benchlog" validate "$out/benchmark.log"
    begin_phase "merge into benchlog-demo/benchmark.db"
    "$build/bin/benchlog" merge -d "$out/benchmark.db" "$out/benchmark.log"
    begin_phase "summary"
    "$build/bin/benchlog" info "$out/benchmark.db"
    if "$build/bin/benchlog" report "$out/benchmark.db" -o "$out/report.html" 2>/dev/null; then
      echo "report: $out/report.html" >&2
    fi
    if "$build/bin/benchlog" serve --help >/dev/null 2>&1; then
      echo "explore in the browser: $build/bin/benchlog serve $out/benchmark.db" >&2
    fi
    if $python_module; then
      begin_phase "read the log from Python (PYTHONPATH=$(basename "$build")/python)"
      PYTHONPATH="$build/python" /usr/bin/python3 -c "import benchlog, sys; runs = benchlog.read(sys.argv[1]).runs(); print(runs.shape); print(runs.groupby('planner')['time'].median())" "$out/benchmark.log"
    fi
    ;;
  test)
    begin_phase "install Debian packages (test)"
    install_missing "${test_packages[@]}"
    begin_phase "build (all targets)"
    configure_and_build "$build" -- "${optimised[@]}" "${werror[@]}"
    begin_phase "tests (ctest -j $jobs)"
    # The reference script's results, kept by their inputs for the sanitizer pass and for
    # suites that build the same reference databases (tests/support/reference_cache.hpp).
    export BENCHLOG_REFERENCE_CACHE="$build/reference-cache"
    rm -rf "$BENCHLOG_REFERENCE_CACHE"
    (cd "$build" && ctest --output-on-failure -j "$jobs" --timeout 600)
    if [[ "${FUZZ:-${CI:-false}}" == "true" ]]; then fuzz; fi
    if [[ "${SANITIZE:-${CI:-false}}" == "true" ]]; then sanitize; fi
    ;;
  *)
    echo "usage: scripts/setup.sh demo|test" >&2
    exit 2
    ;;
esac
