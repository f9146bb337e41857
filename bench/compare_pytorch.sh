#!/usr/bin/env bash
# One PPO update pass (20000 samples, minibatch 64, 64x64 actor and two critics, single-threaded float) in C++
# (bench_nn) and in PyTorch (pytorch_ppo_update.py) in the same run, the PyTorch side twice: with the environment
# as it is and with OpenBLAS's core-type and L2-size overrides removed. Prints a table of ms per pass (median of
# the repetitions, CPU time: robust to other load on the machine), the C++ speed-up, GFLOP/s and the core's peak.
#
#   BUILD_DIR=build-nn bench/compare_pytorch.sh [--benchmark_repetitions=3]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build_dir="${BUILD_DIR:-$here/../build}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

echo "load before: $(uptime)"
"$build_dir/bench/bench_nn" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json "$@" > "$scratch/cpp.json"
/usr/bin/python3 "$here/pytorch_ppo_update.py" > "$scratch/torch.jsonl"
env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/pytorch_ppo_update.py" \
  > "$scratch/torch_plain_blas.jsonl"
echo "load after: $(uptime)"

/usr/bin/python3 - "$scratch" <<'EOF'
import json, re, sys
scratch = sys.argv[1]
cpp = {}
for run in json.load(open(f"{scratch}/cpp.json"))["benchmarks"]:
    if run.get("aggregate_name") == "median":
        cpp[int(re.search(r"obs:(\d+)", run["run_name"]).group(1))] = run
def torch_runs(name):
    return {r["obs"]: r for r in map(json.loads, open(f"{scratch}/{name}").read().splitlines())}
torch_env, torch_plain = torch_runs("torch.jsonl"), torch_runs("torch_plain_blas.jsonl")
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
EOF
