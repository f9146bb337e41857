#!/usr/bin/env bash
# OmniSafe's PointGoal1 table at its budget: PPO-Lagrangian and CPO on SafetyPointGoal1-v0, 1e7 steps, seeds 0 1 2
# (scripts/baselines_1e7.sh: settings, resuming, SEEDS, ALGORITHMS, JOBS). About 75 min per run on one core here.
set -euo pipefail
ENVS=SafetyPointGoal1-v0 exec "$(dirname "${BASH_SOURCE[0]}")/baselines_1e7.sh" "$@"
