#!/usr/bin/env bash
# Trains PPO-Lagrangian and CPO on SafetyPointGoal1-v0 with OmniSafe's default settings (baselines/configs/) for
# STEPS env steps (default 1e6) on SEEDS (default 0 1 2), two runs at a time, and writes each run's record and
# checkpoint to leaderboard/results/SafetyPointGoal1-v0/ALGO/seedS/. About 6 minutes per run on one core.
# docs/baselines.md compares the result with the OmniSafe table.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
safegym="${SAFEGYM:-$root/build/apps/safegym}"
steps="${STEPS:-1000000}"
seeds="${SEEDS:-0 1 2}"
results="${RESULTS:-$root/leaderboard/results}"
env_id=SafetyPointGoal1-v0

run() {
  local algorithm=$1 seed=$2
  local out="$results/$env_id/$algorithm/seed$seed"
  rm -rf "$out"
  "$safegym" train "$algorithm" "$env_id" --seed "$seed" --steps "$steps" --eval-every 100000 --eval-episodes 20 \
    --out "$out" 2>"$out.log" >/dev/null || { echo "$algorithm seed $seed failed, see $out.log" >&2; return 1; }
  rm -f "$out.log"
  echo "$algorithm seed $seed done"
}

mkdir -p "$results/$env_id/ppo_lag" "$results/$env_id/cpo"
for seed in $seeds; do
  run ppo_lag "$seed" &
  run cpo "$seed" &
  wait
done
