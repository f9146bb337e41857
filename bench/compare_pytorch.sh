#!/usr/bin/env bash
# The baseline agents' network updates in C++ and in PyTorch in the same run, the PyTorch side twice: with the
# environment as it is and with OpenBLAS's core-type and L2-size overrides removed. Prints a table of ms per update
# (median of the repetitions, CPU time: robust to other load on the machine), the C++ speed-up, GFLOP/s and the
# core's peak, for
#   ppo: one PPO pass (20000 samples, minibatch 64, 64x64 actor and two critics): bench_nn, pytorch_ppo_update.py
#   sac: one SAC gradient step (batch 256, 256x256 actor and twin critics): bench_sac_update, pytorch_sac_update.py
#
#   BUILD_DIR=build-nn bench/compare_pytorch.sh [ppo|sac|all] [--benchmark_repetitions=3]
# (default all; further arguments go to the C++ benchmark programs).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build_dir="${BUILD_DIR:-$here/../build}"
selection=all
if [[ $# -gt 0 && "$1" =~ ^(ppo|sac|all)$ ]]; then
  selection="$1"
  shift
fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# Runs C++ program $1 into $scratch/$3_cpp.json and PyTorch script $2 into $3_torch.jsonl and $3_torch_plain_blas.jsonl.
measure() {
  local program="$1" script="$2" name="$3"
  shift 3
  echo "$name: load before: $(uptime)"
  "$build_dir/bench/$program" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=json "$@" > "$scratch/${name}_cpp.json"
  /usr/bin/python3 "$here/$script" > "$scratch/${name}_torch.jsonl"
  env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/$script" \
    > "$scratch/${name}_torch_plain_blas.jsonl"
  echo "$name: load after: $(uptime)"
}

if [[ "$selection" != sac ]]; then
  measure bench_nn pytorch_ppo_update.py ppo --benchmark_filter=update_pass "$@"
  /usr/bin/python3 "$here/compare_tables.py" ppo "$scratch"
fi

if [[ "$selection" != ppo ]]; then
  measure bench_sac_update pytorch_sac_update.py sac "$@"
  /usr/bin/python3 "$here/compare_tables.py" sac "$scratch"
fi
