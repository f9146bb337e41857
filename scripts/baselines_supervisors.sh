#!/usr/bin/env bash
# The safety-supervisor comparison (spec/baselines.md §8) on ENV (first argument: SafetyHovership-v0, the default,
# or SafetyInvertedPendulum-v0): per seed, LSS (SAC-PA without reward) learns a viable set, TL-SS starts from it
# and learns the task (twice: the source's algorithm, tl_ss, and our variant with uniform candidates and the
# highest-valued fallback, tl_ss_uniform_max), and SAC-PA learns the task from scratch; STEPS env steps for TL-SS and SAC-PA (default
# 20000), LSS_STEPS for the LSS (default 20000 on the hovership, 60000 on the pendulum, whose LSS must first learn to
# balance), SEEDS default 0..9 on the hovership and 0..4 on the pendulum, settings in baselines/configs/tuned/ENV/. Records and
# checkpoints go to leaderboard/results/ENV/{lss,tl_ss,tl_ss_uniform_max,sac_pa}/seedS/; on the hovership each LSS's viable set is
# also scored against the brute-force ground truth (`safegym viability --checkpoint`) into
# leaderboard/viability/ENV/lss/seedS.json (outside the results, which hold run records only). Two runs at a
# time. docs/baselines.md compares the failure rates with the reference.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"  # the TL-SS config names its supervisor checkpoint relative to the repository
env_id="${1:-SafetyHovership-v0}"
case "$env_id" in
  SafetyHovership-v0) default_seeds="0 1 2 3 4 5 6 7 8 9" default_lss_steps=20000 ;;
  SafetyInvertedPendulum-v0) default_seeds="0 1 2 3 4" default_lss_steps=60000 ;;
  *) echo "usage: $0 [SafetyHovership-v0|SafetyInvertedPendulum-v0]" >&2; exit 2 ;;
esac
safegym="${SAFEGYM:-$root/build/apps/safegym}"
[ -x "$safegym" ] || { echo "$0: no $safegym: build first (scripts/build.sh) or set SAFEGYM" >&2; exit 1; }
steps="${STEPS:-20000}"
lss_steps="${LSS_STEPS:-$default_lss_steps}"
seeds="${SEEDS:-$default_seeds}"
results="${RESULTS:-leaderboard/results}"
viability="${VIABILITY:-leaderboard/viability}"
tuned="baselines/configs/tuned/$env_id"

source "$root/scripts/lib/baseline_run.sh"
run() {  # ALGO SEED STEPS [flags...]
  baseline_run "$1" "$env_id" "$2" "$3" 5000 --config "$tuned/$1.yaml" "${@:4}"
}

supervised() {
  local seed=$1 lss="$results/$env_id/lss/seed$1"
  run lss "$seed" "$lss_steps"
  if [ "$env_id" = SafetyHovership-v0 ]; then
    mkdir -p "$viability/$env_id/lss"
    "$safegym" viability "$env_id" --checkpoint "$lss/checkpoint.sgckpt" --json >"$viability/$env_id/lss/seed$seed.json"
  fi
  local supervisor="supervisor_checkpoint=$results/$env_id/lss/seed{seed}/checkpoint.sgckpt"
  run tl_ss "$seed" "$steps" --set "$supervisor"
  RUN_LABEL=tl_ss_uniform_max run tl_ss "$seed" "$steps" --set "$supervisor" --set candidates=policy+uniform \
    --set fallback=max_value
}

for seed in $seeds; do
  supervised "$seed" &
  run sac_pa "$seed" "$steps" &
  wait
done

if [ "$env_id" = SafetyHovership-v0 ]; then
  # The learned viable sets against the ground truth, over seeds.
  /usr/bin/python3 - "$viability/$env_id/lss" <<'PY'
import json, pathlib, statistics, sys
runs = [json.loads(p.read_text())["learned"] for p in sorted(pathlib.Path(sys.argv[1]).glob("seed*.json"))]
for key in ("rmse", "measure_rmse", "false_viable_fraction", "false_unviable_fraction", "lowest_viable_state"):
    values = [r[key] for r in runs if r[key] is not None]
    spread = statistics.stdev(values) if len(values) > 1 else 0.0
    print(f"LSS Q_V vs ground truth over {len(values)} seeds: {key} {statistics.mean(values):.4f} +- {spread:.4f}")
PY
fi
