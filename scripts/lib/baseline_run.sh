# Sourced by scripts/baselines_*.sh: baseline_run ALGO ENV SEED STEPS EVAL_EVERY [extra train flags...] trains one
# run into $results/ENV/LABEL/seedSEED/ with `safegym train` (needs $safegym and $results), keeping its stderr in a
# log beside the run only when it fails. LABEL is $RUN_LABEL if set (two configs of one agent, e.g. wcsac_0.1),
# else ALGO.
baseline_run() {
  local algorithm=$1 env_id=$2 seed=$3 steps=$4 eval_every=$5
  shift 5
  local out="$results/$env_id/${RUN_LABEL:-$algorithm}/seed$seed"
  rm -rf "$out"
  mkdir -p "$(dirname "$out")"
  "$safegym" train "$algorithm" "$env_id" --seed "$seed" --steps "$steps" --eval-every "$eval_every" \
    --eval-episodes 20 --out "$out" "$@" 2>"$out.log" >/dev/null ||
    { echo "$algorithm seed $seed on $env_id failed, see $out.log" >&2; return 1; }
  rm -f "$out.log"
  echo "$algorithm seed $seed on $env_id done"
}
