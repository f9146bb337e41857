#!/usr/bin/env bash
# The soak run (docs/testing.md, "Soak"): every registered id for STEPS_PER_ID steps (default 100000, so 1e7
# steps over the 100 state ids; a Vision id at most 1000, the tool's --image-steps) with random and extreme
# actions, then a VectorEnv of each env family on 2 threads for VECTOR_STEPS steps (default 10000, 4 envs);
# tests/soak_tool.cc says what it checks. Builds the tool in BUILD_DIR (default build/) first; runs under nice
# (NICE, default 10). SHARDS=N (default 1) splits the ids and families over N processes run side by side
# (--shard K/N). The per-id lines and the summaries also go to BUILD_DIR/soak.log. Extra arguments go to the
# tool (e.g. --only SafetyAnt). Exits non-zero if any shard found a violation.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
shards="${SHARDS:-1}"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "soak.sh: SHARDS must be a positive integer, got '$shards'" >&2; exit 2; }
[ -f "$build_dir/CMakeCache.txt" ] || cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" --target safegym_soak -j "${JOBS:-$(nproc)}" >/dev/null
soak=(nice -n "${NICE:-10}" "$build_dir/tests/safegym_soak" --steps-per-id "${STEPS_PER_ID:-100000}"
      --vector-steps "${VECTOR_STEPS:-10000}")
if [ "$shards" -eq 1 ]; then
  "${soak[@]}" "$@" | tee "$build_dir/soak.log"
  exit "${PIPESTATUS[0]}"
fi
pids=()
for ((k = 0; k < shards; ++k)); do
  "${soak[@]}" --shard "$k/$shards" "$@" > "$build_dir/soak.$k.log" 2>&1 &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
cat "$build_dir"/soak.[0-9]*.log | tee "$build_dir/soak.log"
# One line over all shards: the sum of the shards' summary lines.
awk '/^soak: [0-9]+ ids/ {i += $2; f += $5; s += $8; e += $10; p += $12; r += $16; v += $20}
     END {printf "soak: all %d shards: %d ids and %d VectorEnv families, %d steps, %d episodes, %d physics errors, %d NaN/inf actions refused, %d violations\n", n, i, f, s, e, p, r, v}' \
  n="$shards" "$build_dir/soak.log" | tee -a "$build_dir/soak.log"
exit "$status"
