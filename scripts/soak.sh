#!/usr/bin/env bash
# The soak run (docs/testing.md, "Soak"): every registered id for STEPS_PER_ID steps (default 100000, so 1e7
# steps over the 100 ids) with random and extreme actions, then a VectorEnv of each env family on 2 threads
# for VECTOR_STEPS steps (default 10000, 4 envs); tests/soak_tool.cc says what it checks. Builds the tool in
# BUILD_DIR (default build/) first; runs under nice. The per-id lines and the summary also go to
# BUILD_DIR/soak.log. Extra arguments go to the tool (e.g. --only SafetyAnt).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
[ -f "$build_dir/CMakeCache.txt" ] || cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" --target safegym_soak -j "${JOBS:-$(nproc)}" >/dev/null
nice -n "${NICE:-10}" "$build_dir/tests/safegym_soak" --steps-per-id "${STEPS_PER_ID:-100000}" \
  --vector-steps "${VECTOR_STEPS:-10000}" "$@" | tee "$build_dir/soak.log"
