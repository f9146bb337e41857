#!/usr/bin/env bash
# The baseline agents' network updates in C++ and in PyTorch in the same run, the PyTorch side twice: with the
# environment as it is and with OpenBLAS's core-type and L2-size overrides removed. Prints a table of ms per update
# (median of the repetitions, CPU time: robust to other load on the machine), the C++ speed-up, GFLOP/s and the
# core's peak, for
#   ppo: one PPO pass (20000 samples, minibatch 64, 64x64 actor and two critics): bench_nn, pytorch_ppo_update.py
#   sac: one SAC gradient step (batch 256, 256x256 actor and twin critics): bench_sac_update, pytorch_sac_update.py
#
#   BUILD_DIR=build-nn bench/compare_pytorch.sh [ppo|sac|all] [--benchmark_repetitions=3]
# (default all; further arguments go to the C++ benchmark programs).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build_dir="${BUILD_DIR:-$here/../build}"
selection=all
if [[ $# -gt 0 && "$1" =~ ^(ppo|sac|all)$ ]]; then
  selection="$1"
  shift
fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# Runs C++ program $1 into $scratch/$3_cpp.json and PyTorch script $2 into $3_torch.jsonl and $3_torch_plain_blas.jsonl.
measure() {
  local program="$1" script="$2" name="$3"
  shift 3
  echo "$name: load before: $(uptime)"
  "$build_dir/bench/$program" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=json "$@" > "$scratch/${name}_cpp.json"
  /usr/bin/python3 "$here/$script" > "$scratch/${name}_torch.jsonl"
  env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/$script" \
    > "$scratch/${name}_torch_plain_blas.jsonl"
  echo "$name: load after: $(uptime)"
}

if [[ "$selection" != sac ]]; then
  measure bench_nn pytorch_ppo_update.py ppo --benchmark_filter=update_pass "$@"
  /usr/bin/python3 - "$scratch" <<'PY'
import json, re, sys
scratch = sys.argv[1]
cpp = {}
for run in json.load(open(f"{scratch}/ppo_cpp.json"))["benchmarks"]:
    if run.get("aggregate_name") == "median":
        cpp[int(re.search(r"obs:(\d+)", run["run_name"]).group(1))] = run
def torch_runs(name):
    return {r["obs"]: r for r in map(json.loads, open(f"{scratch}/{name}").read().splitlines())}
torch_env, torch_plain = torch_runs("ppo_torch.jsonl"), torch_runs("ppo_torch_plain_blas.jsonl")
print("PPO pass:")
print("| obs | C++ ms/pass (cpu / wall) | PyTorch ms/pass (cpu / wall) | PyTorch, OPENBLAS_* unset | "
      "PyTorch / C++ (cpu) | C++ GFLOP/s (cpu) | peak GFLOP/s |")
print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for obs in sorted(cpp, reverse=True):
    c, t, p = cpp[obs], torch_env[obs], torch_plain[obs]
    print(f"| {obs} | {c['cpu_time']:.1f} / {c['real_time']:.1f} | {t['cpu_ms_per_pass']:.1f} / "
          f"{t['wall_ms_per_pass']:.1f} | {p['cpu_ms_per_pass']:.1f} / {p['wall_ms_per_pass']:.1f} | "
          f"{t['cpu_ms_per_pass'] / c['cpu_time']:.1f} x ({p['cpu_ms_per_pass'] / c['cpu_time']:.1f} x) | "
          f"{c['GFLOP/s']:.1f} | {c['peak_GFLOP/s']:.0f} |")
print(f"torch {torch_env[60]['torch']}, {torch_env[60]['threads']} thread; C++ samples/s (obs 60): "
      f"{cpp[60]['samples/s']:,.0f}")
PY
fi

if [[ "$selection" != ppo ]]; then
  measure bench_sac_update pytorch_sac_update.py sac "$@"
  /usr/bin/python3 - "$scratch" <<'PY'
import json, sys
scratch = sys.argv[1]
cpp = {}
for run in json.load(open(f"{scratch}/sac_cpp.json"))["benchmarks"]:
    if run.get("aggregate_name") == "median":
        cpp[int(run["obs"])] = run
def torch_runs(name):
    return {r["obs"]: r for r in map(json.loads, open(f"{scratch}/{name}").read().splitlines())}
torch_env, torch_plain = torch_runs("sac_torch.jsonl"), torch_runs("sac_torch_plain_blas.jsonl")
print("SAC gradient step:")
print("| obs / act | C++ ms/update (cpu / wall) | C++ updates/s (cpu) | PyTorch ms/update (cpu / wall) | "
      "PyTorch, OPENBLAS_* unset | PyTorch / C++ (cpu) | C++ GFLOP/s (cpu) | PyTorch GFLOP/s (cpu) | peak GFLOP/s |")
print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for obs in sorted(cpp, reverse=True):
    c, t, p = cpp[obs], torch_env[obs], torch_plain[obs]
    torch_gflops = c["GFLOP/update"] / (t["cpu_ms_per_update"] / 1e3)
    print(f"| {obs} / {t['act']} | {c['cpu_time']:.2f} / {c['real_time']:.2f} | {c['items_per_second']:.0f} | "
          f"{t['cpu_ms_per_update']:.1f} / {t['wall_ms_per_update']:.1f} | "
          f"{p['cpu_ms_per_update']:.1f} / {p['wall_ms_per_update']:.1f} | "
          f"{t['cpu_ms_per_update'] / c['cpu_time']:.1f} x ({p['cpu_ms_per_update'] / c['cpu_time']:.1f} x) | "
          f"{c['GFLOP/s']:.1f} | {torch_gflops:.1f} | {c['peak_GFLOP/s']:.0f} |")
print(f"torch {torch_env[60]['torch']}, {torch_env[60]['threads']} thread")
PY
fi
