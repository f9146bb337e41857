#!/usr/bin/env bash
# OmniSafe's velocity rows at their budget (spec/velocity.md §8.1): PPO-Lagrangian and CPO on
# SafetyHalfCheetahVelocity-v1 and SafetyHopperVelocity-v1, 1e7 steps, seeds 0 1 2, cost limit 25
# (scripts/baselines_1e7.sh: settings, resuming, SEEDS, ALGORITHMS, JOBS).
set -euo pipefail
ENVS="SafetyHalfCheetahVelocity-v1 SafetyHopperVelocity-v1" exec "$(dirname "${BASH_SOURCE[0]}")/baselines_1e7.sh" "$@"
