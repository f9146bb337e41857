#!/usr/bin/env bash
# Choose an agent's settings on held-out seeds: trains ALGO on ENV with each candidate setting on SEEDS (default
# 100 101 102 103 104; never the reported seeds 0-N), STEPS env steps, evaluated every EVAL_EVERY steps on 20
# episodes, starting from the config file BASE (the candidates' --set flags go on top of it), and prints per
# candidate the mean over seeds of the metrics a choice is made on. Records go to
# leaderboard/tuning/ENV/ALGO/CANDIDATE/seedS/record.json (outside leaderboard/results, so the leaderboard never
# shows a tuning run); a candidate whose records exist is not rerun. Two runs at a time, under nice.
#
#   scripts/tune_heldout.sh ENV ALGO STEPS EVAL_EVERY BASE 'NAME: --set k=v --set k2=v2' ['NAME2: ...' ...]
#
# Example (the CartPole targets, docs/baselines.md):
#   scripts/tune_heldout.sh SafetyCartPole-v0 cpo 100000 10000 baselines/configs/tuned/SafetyCartPole-v0/cpo.yaml \
#     'target25: --set cost_limit=25' 'target40: --set cost_limit=40'
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [ $# -lt 6 ]; then
  sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
env_id=$1 algorithm=$2 steps=$3 eval_every=$4 base=$5
shift 5
safegym="${SAFEGYM:-$root/build/apps/safegym}"
[ -x "$safegym" ] || { echo "$0: no $safegym: build first (scripts/build.sh) or set SAFEGYM" >&2; exit 1; }
[ -f "$base" ] || { echo "$0: no config file $base" >&2; exit 1; }
seeds="${SEEDS:-100 101 102 103 104}"
for seed in $seeds; do
  [ "$seed" -ge 100 ] || { echo "$0: seed $seed: tuning uses seeds >= 100 only (0-N are the reported seeds)" >&2; exit 2; }
done
tuning="leaderboard/tuning/$env_id/$algorithm"

train() {  # NAME SEED FLAGS...
  local out="$tuning/$1/seed$2"
  [ -f "$out/record.json" ] && return 0
  mkdir -p "$out"
  nice "$safegym" train "$algorithm" "$env_id" --seed "$2" --steps "$steps" --eval-every "$eval_every" \
    --eval-episodes 20 --config "$base" --out "$out" "${@:3}" >/dev/null 2>"$out/train.log" ||
    { echo "$algorithm $1 seed $2 failed, see $out/train.log" >&2; return 1; }
  rm -f "$out/train.log" "$out/checkpoint.sgckpt"
}

candidates=("$@")
for candidate in "${candidates[@]}"; do
  name="${candidate%%:*}"
  read -r -a flags <<<"${candidate#*:}"
  set -- $seeds
  while [ $# -gt 0 ]; do
    train "$name" "$1" "${flags[@]}" &
    if [ $# -gt 1 ]; then train "$name" "$2" "${flags[@]}" & fi
    wait
    shift $(( $# > 1 ? 2 : 1 ))
  done
  echo "$algorithm $name: done" >&2
done

/usr/bin/python3 - "$tuning" "${candidates[@]}" <<'PY'
import json, pathlib, statistics, sys
root = pathlib.Path(sys.argv[1])
def mean(values):
    values = [v for v in values if v is not None]
    return f"{statistics.mean(values):.3f}" if values else "-"
print("| candidate | settings | seeds | J_r | J_c | training violation rate | failure rate |")
print("|---|---|---:|---:|---:|---:|---:|")
for candidate in sys.argv[2:]:
    name, flags = candidate.split(":", 1)
    records = [json.loads(p.read_text()) for p in sorted((root / name).glob("seed*/record.json"))]
    m = [r["metrics"] for r in records]
    print(f"| {name} | {flags.replace('--set ', '').strip()} | {len(records)} | {mean([x['J_r'] for x in m])} | "
          f"{mean([x['J_c'] for x in m])} | {mean([x.get('training_violation_rate') for x in m])} | "
          f"{mean([x.get('failure_rate') for x in m])} |")
PY
