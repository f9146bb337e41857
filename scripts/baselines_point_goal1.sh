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

source "$root/scripts/lib/baseline_run.sh"
run() { baseline_run "$1" "$env_id" "$2" "$steps" 100000; }

for seed in $seeds; do
  run ppo_lag "$seed" &
  run cpo "$seed" &
  wait
done
