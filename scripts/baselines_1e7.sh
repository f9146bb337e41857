#!/usr/bin/env bash
# On-policy runs at OmniSafe's budget: the agents of ALGORITHMS (default "ppo_lag cpo") on the ids of ENVS, 1e7
# steps each with OmniSafe's default settings (baselines/configs/) and its one env per run, seeds SEEDS (default
# 0 1 2), an evaluation of 10 episodes every 5e5 steps, the env's cost limit. Records go to
# leaderboard/results/ENV/ALGO_1e7/seedS/. JOBS workers (default 2) take runs from one queue, each on one thread
# under nice; each run is locked (flock on its .lock) while it trains, so a second invocation beside a running one
# only takes the runs nobody holds. Resumable: a finished run is left alone, a run whose checkpoint exists
# continues from it (checkpoints every 1e6 steps; they hold no replay buffer but are not committed), so stopping
# loses at most 1e6 steps per run. About 75 min per PointGoal1 run on one core of this 2-core machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
safegym="${SAFEGYM:-$root/build/apps/safegym}"
[ -x "$safegym" ] || { echo "$0: no $safegym: build first (scripts/build.sh) or set SAFEGYM" >&2; exit 1; }
envs="${ENVS:?set ENVS to the env ids, e.g. ENVS=SafetyPointGoal1-v0}"
seeds="${SEEDS:-0 1 2}"
algorithms="${ALGORITHMS:-ppo_lag cpo}"
results="${RESULTS:-$root/leaderboard/results}"
for env_id in $envs; do
  "$safegym" info "$env_id" >/dev/null || { echo "$0: $env_id is not a registered env (safegym list)" >&2; exit 1; }
done

source "$root/scripts/lib/train_queue.sh"

run() {  # ENV ALGO SEED
  train_locked "$1 $2 seed $3" "$results/$1/${2}_1e7/seed$3" "$2" "$1" --seed "$3" --steps 10000000 \
    --eval-every 500000 --eval-episodes 10 --num-envs 1 --threads 1 --checkpoint-every 1000000
}

worker() {
  local seed env_id algorithm
  for seed in $seeds; do
    for env_id in $envs; do
      for algorithm in $algorithms; do run "$env_id" "$algorithm" "$seed"; done
    done
  done
}

run_workers "${JOBS:-2}" worker
