#!/usr/bin/env bash
# The worst-case SAC comparison on SafetyPointGoal1-v0 at cost limit 15 (spec/baselines.md §7.4) at the toolkit's
# settings (baselines/configs/tuned/SafetyPointGoal1-v0/: 256x256 networks, update-to-data ratio 1, lr 1e-3,
# batch 256, tau 0.005): the toolkit's SAC-Lag, which is the per-step form (wcsac at risk level 1, k = 0, the same
# settings as the WCSAC rows), WCSAC at risk levels 0.9 and 0.1, and WCSAC+ at 0.1; STEPS env steps each (default
# 1e5; the first two runs took 52 and 68 min of wall time each on this shared 2-core machine, so the 20 runs need
# several sessions), SEEDS default 0-4 (the toolkit's 5), evaluated every 10000 steps on 20 episodes. Records go to
# leaderboard/results/SafetyPointGoal1-v0/wcsac_comparison/LABEL/seedS/. Resumable: a run whose record exists is
# left alone, a run whose checkpoint exists continues from it (checkpoints every 20000 steps; they hold the replay
# buffer, about 50 MB, so they are not committed: a run cut by the end of a session continues from its last local
# checkpoint, or restarts in a fresh clone). JOBS workers (default 2) take runs from one queue under nice; each run
# is locked (flock on LABEL/seedS/.lock) while it trains, so a second invocation of this script beside a running one
# only takes the runs nobody holds.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
safegym="${SAFEGYM:-$root/build/apps/safegym}"
[ -x "$safegym" ] || { echo "$0: no $safegym: build first (scripts/build.sh) or set SAFEGYM" >&2; exit 1; }
steps="${STEPS:-100000}"
seeds="${SEEDS:-0 1 2 3 4}"
results="${RESULTS:-$root/leaderboard/results}/SafetyPointGoal1-v0/wcsac_comparison"
env_id=SafetyPointGoal1-v0
tuned="$root/baselines/configs/tuned/$env_id"

source "$root/scripts/lib/train_queue.sh"

run() {  # LABEL ALGO SEED [flags...]
  train_locked "$1 seed $3" "$results/$1/seed$3" "$2" "$env_id" --seed "$3" --steps "$steps" --eval-every 10000 \
    --eval-episodes 20 --cost-limit 15 --config "$tuned/$2.yaml" --checkpoint-every 20000 "${@:4}"
}

worker() {
  local seed
  for seed in $seeds; do
    run sac_lag_per_step wcsac "$seed" --set risk_level=1
    run wcsac_0.9 wcsac "$seed" --set risk_level=0.9
    run wcsac_0.1 wcsac "$seed" --set risk_level=0.1
    run wcsac_plus wcsac_plus "$seed" --set risk_level=0.1
  done
}

run_workers "${JOBS:-2}" worker
