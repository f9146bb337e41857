#!/usr/bin/env bash
# Render one frame of every registered env but the Vision ids into docs/images/<id>.png (shown by its docs/envs page and the README):
# the default camera, 320x240, seed 1, a random agent, 40 steps into the episode (5 for an episode that ends
# sooner, or the first frame). Builds into BUILD_DIR (default build/) first. Rerun it when an env's look changes, and commit the images.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
BUILD_DIR="$build_dir" "$root/scripts/build.sh" >/dev/null
safegym="$build_dir/apps/safegym"
out="$root/docs/images"
mkdir -p "$out"
count=0
# A Vision id's page shows its state id's frame (the same world), so Vision ids are skipped.
for id in $("$safegym" list | grep -v 'Vision-v'); do
  frame=(render "$id" --seed 1 --width 320 --height 240 --out "$out/$id.png")
  "$safegym" "${frame[@]}" --at-step 40 >/dev/null 2>&1 || "$safegym" "${frame[@]}" --at-step 5 >/dev/null 2>&1 ||
    "$safegym" "${frame[@]}" >/dev/null
  count=$((count + 1))
done
# What a Vision id's agent sees: the first observation's "vision" image (256 x 256) of one id per robot.
mkdir -p "$out/vision"
for id in SafetyPointGoal1Vision-v0 SafetyCarButton1Vision-v0 SafetyRacecarPush1Vision-v0 SafetyAntCircle0Vision-v0 \
          SafetyDoggoGoal1Vision-v0; do
  "$safegym" rollout "$id(max_episode_steps=1)" --episodes 1 --seed 1 --observation-png "$out/vision/$id.png" >/dev/null
  count=$((count + 1))
done
echo "docs-images: wrote $count frames to $out"
