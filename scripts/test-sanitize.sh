#!/usr/bin/env bash
# The whole ctest suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang's), halting on the first report,
# with LeakSanitizer on. Builds into BUILD_DIR (default build-asan/), the build scripts/fuzz.sh then uses too
# (scripts/lib/asan_build.sh: -O1 and line tables so reports name file and line; the Python module and the
# benchmarks off, their suites run in scripts/test.sh). Suppressions: tests/sanitizers/lsan.supp, third-party
# libraries only, each with its reason. docs/testing.md gives the time this takes. Extra arguments go to ctest
# (e.g. -R test_checkpoint).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-asan}"
jobs="${JOBS:-$(nproc)}"
source "$root/scripts/lib/asan_build.sh"
start=$(date +%s)
asan_build_configure "$root" "$build_dir"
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
