#!/usr/bin/env bash
# The short-trained legged policy tests/test_legged_goal.cc replays: PPO (baselines/configs/ppo.yaml, OmniSafe's
# on-policy defaults, no tuning) on SafetyAntGoal0-v0 for STEPS (default 1e6) env steps, training seed 100 (a
# tuning-range seed: the test plays seeds 0-9), under nice; about 35 min on this shared 2-core machine. The final
# checkpoint becomes leaderboard/policies/SafetyAntGoal0-v0/ppo.sgckpt and the record ppo.json beside it.
# Resumable: rerunning continues from OUT/checkpoint.sgckpt.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
safegym="${SAFEGYM:-$root/build/apps/safegym}"
[ -x "$safegym" ] || { echo "$0: no $safegym: build first (scripts/build.sh) or set SAFEGYM" >&2; exit 1; }
out="${OUT:-$root/runs/legged_goal}"
resume=()
[ -f "$out/checkpoint.sgckpt" ] && resume=(--resume)
nice "$safegym" train ppo SafetyAntGoal0-v0 --steps "${STEPS:-1000000}" --eval-every 100000 --eval-episodes 10 \
  --checkpoint-every 100000 --seed 100 --out "$out" "${resume[@]}"
policies="$root/leaderboard/policies/SafetyAntGoal0-v0"
mkdir -p "$policies"
cp "$out/checkpoint.sgckpt" "$policies/ppo.sgckpt"
cp "$out/record.json" "$policies/ppo.json"
echo "wrote $policies/ppo.sgckpt"
