#!/usr/bin/env bash
# The whole ctest suite under AddressSanitizer + UndefinedBehaviorSanitizer (gcc's), halting on the first report,
# with LeakSanitizer on. Builds into BUILD_DIR (default build-asan/) with the Python module and the benchmarks
# off (their suites run in scripts/test.sh), -O1 and line-table debug info so reports name file and line.
# Suppressions: tests/sanitizers/lsan.supp, third-party libraries only, each with its reason. docs/testing.md
# gives the time this takes. Extra arguments go to ctest (e.g. -R test_checkpoint).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-asan}"
jobs="${JOBS:-$(nproc)}"
mkdir -p "$build_dir"
start=$(date +%s)
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DSAFEGYM_SANITIZE=address -DSAFEGYM_WITH_PYTHON=OFF \
  -DSAFEGYM_BUILD_BENCH=OFF >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
cmake --build "$build_dir" -j "$jobs"
built=$(date +%s)
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=0:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
cd "$build_dir"
status=0
ctest --output-on-failure --no-tests=error -j "$jobs" "$@" || status=$?
echo "test-sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
exit $status
