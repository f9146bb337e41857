#!/usr/bin/env bash
# Set up, build, and run every test through ctest. ctest's summary is the last thing printed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
BUILD_DIR="$build_dir" "$root/scripts/build.sh"
cd "$build_dir"
ctest --output-on-failure -j "${JOBS:-$(nproc)}"
