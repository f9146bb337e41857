#!/usr/bin/env bash
# The safety-supervisor comparison on SafetyHovership-v0 (spec/baselines.md §8): per seed, LSS (SAC-PA without
# reward) learns a viable set, TL-SS starts from it and learns the task, and SAC-PA learns the task from scratch;
# STEPS env steps each (default 20000 = 400 episodes), SEEDS default 0..9, settings in
# baselines/configs/tuned/SafetyHovership-v0/. Records and checkpoints go to
# leaderboard/results/SafetyHovership-v0/{lss,tl_ss,sac_pa}/seedS/, and each LSS's viable set is scored against the
# brute-force ground truth (`safegym viability --checkpoint`) into .../lss/seedS/viability.json. Two runs at a
# time, about 15 s each on one core. docs/baselines.md compares the failure rates with the reference.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"  # the TL-SS config names its supervisor checkpoint relative to the repository
safegym="${SAFEGYM:-$root/build/apps/safegym}"
steps="${STEPS:-20000}"
seeds="${SEEDS:-0 1 2 3 4 5 6 7 8 9}"
results="${RESULTS:-leaderboard/results}"
env_id=SafetyHovership-v0
tuned="baselines/configs/tuned/$env_id"

source "$root/scripts/lib/baseline_run.sh"
run() { baseline_run "$1" "$env_id" "$2" "$steps" 5000 --config "$tuned/$1.yaml" "${@:3}"; }

supervised() {
  local seed=$1
  run lss "$seed"
  "$safegym" viability "$env_id" --checkpoint "$results/$env_id/lss/seed$seed/checkpoint.sgckpt" --json \
    >"$results/$env_id/lss/seed$seed/viability.json"
  run tl_ss "$seed" --set "supervisor_checkpoint=$results/$env_id/lss/seed{seed}/checkpoint.sgckpt"
}

for seed in $seeds; do
  supervised "$seed" &
  run sac_pa "$seed" &
  wait
done
