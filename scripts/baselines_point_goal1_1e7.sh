#!/usr/bin/env bash
# OmniSafe's PointGoal1 table at its budget: PPO-Lagrangian and CPO on SafetyPointGoal1-v0 with OmniSafe's default
# settings (baselines/configs/) and its one env per run, 1e7 steps, seeds 0 1 2 (SEEDS), an evaluation of 10
# episodes every 5e5 steps, the agents of ALGORITHMS (default "ppo_lag cpo") side by side, each on one thread,
# under nice. Resumable: a run whose checkpoint
# exists continues from it (checkpoints every 1e6 steps, in leaderboard/results/SafetyPointGoal1-v0/ALGO_1e7/seedS/),
# so stopping the script and running it again loses at most 1e6 steps per run; a finished run is left alone.
# About 75 min per run on one core of this 2-core machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
safegym="${SAFEGYM:-$root/build/apps/safegym}"
[ -x "$safegym" ] || { echo "$0: no $safegym: build first (scripts/build.sh) or set SAFEGYM" >&2; exit 1; }
seeds="${SEEDS:-0 1 2}"
algorithms="${ALGORITHMS:-ppo_lag cpo}"
results="${RESULTS:-$root/leaderboard/results}"
env_id=SafetyPointGoal1-v0

run() {  # ALGO SEED
  local out="$results/$env_id/${1}_1e7/seed$2" resume=()
  [ -f "$out/record.json" ] && { echo "$1 seed $2: done ($out/record.json)"; return 0; }
  [ -f "$out/checkpoint.sgckpt" ] && resume=(--resume)
  mkdir -p "$out"
  nice "$safegym" train "$1" "$env_id" --seed "$2" --steps 10000000 --eval-every 500000 --eval-episodes 10 \
    --num-envs 1 --threads 1 --checkpoint-every 1000000 --out "$out" "${resume[@]}" >/dev/null 2>>"$out/train.log" ||
    { echo "$1 seed $2 failed, see $out/train.log" >&2; return 1; }
  rm -f "$out/train.log"
  echo "$1 seed $2 done"
}

for seed in $seeds; do
  for algorithm in $algorithms; do run "$algorithm" "$seed" & done
  wait
done
