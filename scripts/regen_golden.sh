#!/usr/bin/env bash
# Rewrite tests/golden/ (the golden trajectories test_golden compares with) from the current behaviour of every
# registered env, and remove the files of ids no longer registered. Run it only when behaviour changes on
# purpose, and commit the rewritten files with that change. Builds into BUILD_DIR (default: build/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
BUILD_DIR="$build_dir" "$root/scripts/build.sh" -DSAFEGYM_BUILD_TESTS=ON
"$build_dir/tests/safegym_golden_tool" "$root/tests/golden"
git -C "$root" status --short -- tests/golden
