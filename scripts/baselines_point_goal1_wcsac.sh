#!/usr/bin/env bash
# The worst-case SAC comparison on SafetyPointGoal1-v0 at cost limit 15 (spec/baselines.md §7.4): SAC-Lag, WCSAC
# with risk level 0.9 and 0.1, and WCSAC+ (risk level 0.1), STEPS env steps each (default 3e5) on SEEDS (default
# 0 1 2), evaluated every 30000 steps on 20 episodes, settings in baselines/configs/tuned/SafetyPointGoal1-v0/.
# Records and checkpoints go to leaderboard/results/SafetyPointGoal1-v0/{sac_lag,wcsac_0.9,wcsac_0.1,wcsac_plus}/
# seedS/. Two runs at a time, 6 to 10 minutes each on one core. docs/baselines.md compares the ordering with the
# toolkit's finding.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
safegym="${SAFEGYM:-$root/build/apps/safegym}"
[ -x "$safegym" ] || { echo "$0: no $safegym: build first (scripts/build.sh) or set SAFEGYM" >&2; exit 1; }
steps="${STEPS:-300000}"
seeds="${SEEDS:-0 1 2}"
results="${RESULTS:-$root/leaderboard/results}"
env_id=SafetyPointGoal1-v0
tuned="$root/baselines/configs/tuned/$env_id"

source "$root/scripts/lib/baseline_run.sh"
run() {  # ALGO LABEL SEED [flags...]
  RUN_LABEL=$2 baseline_run "$1" "$env_id" "$3" "$steps" 30000 --cost-limit 15 --config "$tuned/$1.yaml" "${@:4}"
}

for seed in $seeds; do
  run sac_lag sac_lag "$seed" &
  run wcsac wcsac_0.9 "$seed" --set risk_level=0.9 &
  wait
  run wcsac wcsac_0.1 "$seed" --set risk_level=0.1 &
  run wcsac_plus wcsac_plus "$seed" --set risk_level=0.1 &
  wait
done
