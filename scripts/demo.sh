#!/usr/bin/env bash
# Set up, build, and show what safegym does: the registry, then a random-agent rollout over every env.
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
