# The locked work queue of the long-run scripts (scripts/baselines_1e7.sh, scripts/baselines_point_goal1_wcsac.sh);
# sourced, not run. Needs $safegym (the CLI) set by the caller.
#
# train_locked NAME OUT ARGS...: `nice safegym train ARGS... --out OUT` unless OUT/record.json exists or another
#   process holds OUT/.lock (flock); continues from OUT/checkpoint.sgckpt with --resume; the log goes to
#   OUT/train.log and is removed on success. NAME labels the progress lines.
# run_workers JOBS FUNCTION: JOBS copies of FUNCTION in parallel; fails if any fails.

train_locked() {
  local name="$1" out="$2" resume=()
  shift 2
  [ -f "$out/record.json" ] && { echo "$name: done"; return 0; }
  mkdir -p "$out"
  exec 9>"$out/.lock"
  flock -n 9 || { echo "$name: running elsewhere"; return 0; }
  [ -f "$out/record.json" ] && { echo "$name: done"; return 0; }
  [ -f "$out/checkpoint.sgckpt" ] && resume=(--resume)
  echo "$name: training"
  nice "$safegym" train "$@" --out "$out" "${resume[@]}" >/dev/null 2>>"$out/train.log" ||
    { echo "$name failed, see $out/train.log" >&2; return 1; }
  rm -f "$out/train.log" "$out/.lock"
  echo "$name done"
}

run_workers() {
  local jobs="$1" worker="$2" status=0 w
  [[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "$0: JOBS must be a positive integer, got '$jobs'" >&2; return 1; }
  for ((w = 0; w < jobs; w++)); do
    (exec 9>&-; "$worker") &
  done
  for ((w = 0; w < jobs; w++)); do wait -n || status=1; done
  return $status
}
