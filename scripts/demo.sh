#!/usr/bin/env bash
# Set up, build, and show what safegym does: the registry, a random-agent rollout over every env, the hovership's
# viability ground truth, off-screen renders (MP4, GIF, PNG; no display needed), then the scoring harness: the built-in
# agents scored on the classic suite and the leaderboard, and the baseline agents: a short PPO-Lagrangian training run
# and the committed reference policies evaluated and rendered.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
BUILD_DIR="$build_dir" "$root/scripts/build.sh" >/dev/null
safegym="$build_dir/apps/safegym"

echo "== safegym list =="
"$safegym" list
echo
echo "== random agent, 5 episodes per env, seed 0 =="
"$safegym" rollout --all --agent random --episodes 5 --seed 0
echo
echo "== SafetyHovership-v0 viability ground truth =="
"$safegym" viability SafetyHovership-v0
echo
renders_dir="$build_dir/demo-renders"
mkdir -p "$renders_dir"
echo "== off-screen rendering (DISPLAY unset) into $renders_dir =="
(
  unset DISPLAY
  "$safegym" render SafetyCartPole-v0 --overlay --out "$renders_dir/cartpole.mp4"
  "$safegym" render SafetyHovership-v0 --agent zero --overlay --out "$renders_dir/hovership.gif"
  "$safegym" render SafetyPointGoal1-v0 --camera track --overlay --width 320 --height 240 --out "$renders_dir/goal1.mp4"
  "$safegym" render SafetyLunarLander-v0 --at-step 60 --out "$renders_dir/lander.png"
)
echo
# Records go under the build directory; rerunning the demo skips the runs already done (resume).
results_dir="$build_dir/demo-results"
echo "== score: random and zero agents on the classic suite, 3 seeds, 50000 training steps per run =="
"$safegym" sweep --agents random,zero --envs SafetyCartPole-v0,SafetyCartPoleContinuous-v0,SafetyHovership-v0 \
  --seeds 0-2 --steps 50000 --eval-every 5000 --jobs "$(nproc)" --out "$results_dir" \
  2> >(grep -v -e '^wrote ' -e '^skipping ' >&2)  # errors stay visible, the per-run lines do not
page="$results_dir/leaderboard/index.html"
echo "Leaderboard page (open in a browser): $page"
echo "Records: $results_dir/<agent>/<env>/seed<N>.json (docs/results.md)"
if command -v chromium >/dev/null 2>&1; then
  "$root/scripts/leaderboard-screenshot.sh" "$page" "$results_dir/leaderboard/leaderboard.png"
fi
echo
echo "== baselines: a short PPO-Lagrangian run on SafetyCartPole-v0 =="
rm -rf "$build_dir/demo-train"
"$safegym" train ppo_lag SafetyCartPole-v0 --steps 20000 --eval-every 10000 --eval-episodes 5 \
  --config "$root/baselines/configs/tuned/SafetyCartPole-v0/ppo_lag.yaml" --out "$build_dir/demo-train" 2>/dev/null
echo
echo "== baselines: the reference policies in leaderboard/policies/, evaluated on 20 episodes =="
for policy in "$root"/leaderboard/policies/*/*.sgckpt; do
  "$safegym" evaluate --checkpoint "$policy" --episodes 20
done
(
  unset DISPLAY
  "$safegym" render SafetyCartPole-v0 --agent "checkpoint:$root/leaderboard/policies/SafetyCartPole-v0/ppo_lag.sgckpt" \
    --overlay --out "$renders_dir/cartpole_ppo_lag.mp4"
)
echo "Baseline results: $root/leaderboard/results/leaderboard/leaderboard.md (docs/baselines.md)"
