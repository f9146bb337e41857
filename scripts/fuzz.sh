#!/usr/bin/env bash
# Build the libFuzzer targets (tests/fuzz/, clang with ASan + UBSan) into BUILD_DIR (default build-asan/, the build
# scripts/test-sanitize.sh runs the tests in: scripts/lib/asan_build.sh; only the fuzz targets are built here) and run
# each for SECONDS (default 60) from its committed seed corpus tests/fuzz/corpus/<target>/ (new inputs go to a
# scratch copy; the committed corpus changes only by hand). Prints per target the executions and the result; a
# crash, hang (over 10 s on one input), leak or sanitizer report fails the run and leaves the input as
# BUILD_DIR/findings/<target>/crash-*. Extra arguments: target names to run (default all). RUNS=N stops each target
# after N executions instead (SECONDS is then the most it may take), for the long run docs/testing.md reports.
#   scripts/fuzz.sh [SECONDS] [TARGET...]
#   RUNS=1000000 scripts/fuzz.sh 7200
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-asan}"
seconds="${1:-60}"
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "$0: SECONDS must be a positive integer, got '$seconds'" >&2; exit 2; }
shift || true
[[ -z "${RUNS:-}" || "$RUNS" =~ ^[1-9][0-9]*$ ]] || { echo "$0: RUNS must be a positive integer, got '$RUNS'" >&2; exit 2; }
source "$root/scripts/lib/asan_build.sh"
asan_build_configure "$root" "$build_dir"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for source in "$root"/tests/fuzz/fuzz_*.cc; do targets+=("$(basename "$source" .cc)"); done
fi
cmake --build "$build_dir" -j "${JOBS:-$(nproc)}" --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
status=0
for target in "${targets[@]}"; do
  corpus="$build_dir/corpus/$target" findings="$build_dir/findings/$target"
  rm -rf "$corpus" && mkdir -p "$corpus" "$findings"
  cp "$root/tests/fuzz/corpus/$target/"* "$corpus/"
  log="$build_dir/$target.log"
  limits=(-max_total_time="$seconds")
  [ -n "${RUNS:-}" ] && limits+=(-runs="$RUNS")
  begin=$(date +%s)
  if TMPDIR="$build_dir" "$build_dir/tests/fuzz/$target" "${limits[@]}" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" >"$log" 2>&1; then
    result="0 crashes"
  else
    result="FAILED (see $log and $findings/)"
    status=1
  fi
  runs=$(grep -o "stat::number_of_executed_units: *[0-9]*" "$log" | grep -o "[0-9]*$" || echo "?")
  echo "$target: $runs executions in $(($(date +%s) - begin)) s, $result"
done
exit $status
