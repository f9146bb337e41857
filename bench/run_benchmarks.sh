#!/usr/bin/env bash
# Run bench_envs (built beforehand, e.g. by scripts/build.sh) and print, per env, env steps/s, raw-physics
# steps/s of the same model, their ratio and the reset time, all from this one run.
#   bench/run_benchmarks.sh [benchmark flags...]    e.g. --benchmark_filter=Hovership
# BUILD_DIR (default build/ at the repository root) is the build tree; the JSON results go to OUT
# (default BUILD_DIR/bench/bench_envs.json). Extra flags come after the defaults and so override them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
out="${OUT:-$build_dir/bench/bench_envs.json}"
program="$build_dir/bench/bench_envs"
if [ ! -x "$program" ]; then
  echo "run_benchmarks: $program not found; build first (scripts/build.sh, or BUILD_DIR=... for another tree)" >&2
  exit 1
fi

# Five repetitions in random order, reported by their median: a shared VM is noisy, and interleaving spreads
# its drift over all benchmarks alike. The console output goes to stderr so stdout holds only the table.
"$program" --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_out="$out" --benchmark_out_format=json "$@" >&2
python3 "$root/bench/benchmark_table.py" "$out"
