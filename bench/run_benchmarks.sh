#!/usr/bin/env bash
# Run bench_envs and bench_vector (built beforehand, e.g. by scripts/build.sh) and print the env table (env
# steps/s, raw-physics steps/s of the same model, their ratio, reset time, heap per env) and the VectorEnv
# scaling table, all from this run.
#   bench/run_benchmarks.sh [benchmark flags...]    e.g. --benchmark_filter=Hovership
# BUILD_DIR (default build/ at the repository root) is the build tree; the JSON results go to OUT (default
# BUILD_DIR/bench/bench_envs.json) and OUT with _vector before .json. Extra flags come after the defaults and
# so override them; they go to both programs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
out="${OUT:-$build_dir/bench/bench_envs.json}"
out_vector="${out%.json}_vector.json"
for program in bench_envs bench_vector; do
  if [ ! -x "$build_dir/bench/$program" ]; then
    echo "run_benchmarks: $build_dir/bench/$program not found; build first (scripts/build.sh, or BUILD_DIR=...)" >&2
    exit 1
  fi
done

# Five repetitions in random order, reported by their median: a shared VM is noisy, and interleaving spreads
# its drift over all benchmarks alike. The console output goes to stderr so stdout holds only the tables.
run() {
  "$build_dir/bench/$1" --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
    --benchmark_report_aggregates_only=true --benchmark_out="$2" --benchmark_out_format=json "${@:3}" >&2
}
run bench_envs "$out" "$@"
run bench_vector "$out_vector" "$@"
python3 "$root/bench/benchmark_table.py" "$out" "$out_vector"
