"""The tables bench/compare_pytorch.sh prints: one C++ benchmark's medians beside the two PyTorch runs of the same
update (environment as is, OPENBLAS_* unset), matched by observation size.

    compare_tables.py ppo|sac SCRATCH_DIR   (reads SCRATCH/<name>_cpp.json, <name>_torch.jsonl, <name>_torch_plain_blas.jsonl)
"""
import json
import re
import sys


def load(scratch, name, cpp_obs):
    """C++ median runs by observation size, and the two PyTorch runs by observation size."""
    cpp = {cpp_obs(run): run for run in json.load(open(f"{scratch}/{name}_cpp.json"))["benchmarks"]
           if run.get("aggregate_name") == "median"}

    def torch_runs(suffix):
        lines = open(f"{scratch}/{name}_{suffix}.jsonl").read().splitlines()
        return {run["obs"]: run for run in map(json.loads, lines)}

    return cpp, torch_runs("torch"), torch_runs("torch_plain_blas")


def ratio(torch_ms, cpp_ms):
    return f"{torch_ms / cpp_ms:.1f} x"


def ppo_table(scratch):
    cpp, torch_env, torch_plain = load(scratch, "ppo", lambda run: int(re.search(r"obs:(\d+)", run["run_name"]).group(1)))
    print("PPO pass:")
    print("| obs | C++ ms/pass (cpu / wall) | PyTorch ms/pass (cpu / wall) | PyTorch, OPENBLAS_* unset | "
          "PyTorch / C++ (cpu) | C++ GFLOP/s (cpu) | peak GFLOP/s |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for obs in sorted(cpp, reverse=True):
        c, t, p = cpp[obs], torch_env[obs], torch_plain[obs]
        print(f"| {obs} | {c['cpu_time']:.1f} / {c['real_time']:.1f} | {t['cpu_ms_per_pass']:.1f} / "
              f"{t['wall_ms_per_pass']:.1f} | {p['cpu_ms_per_pass']:.1f} / {p['wall_ms_per_pass']:.1f} | "
              f"{ratio(t['cpu_ms_per_pass'], c['cpu_time'])} ({ratio(p['cpu_ms_per_pass'], c['cpu_time'])}) | "
              f"{c['GFLOP/s']:.1f} | {c['peak_GFLOP/s']:.0f} |")
    print(f"torch {torch_env[60]['torch']}, {torch_env[60]['threads']} thread; C++ samples/s (obs 60): "
          f"{cpp[60]['samples/s']:,.0f}")


def sac_table(scratch):
    cpp, torch_env, torch_plain = load(scratch, "sac", lambda run: int(run["obs"]))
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
              f"{ratio(t['cpu_ms_per_update'], c['cpu_time'])} ({ratio(p['cpu_ms_per_update'], c['cpu_time'])}) | "
              f"{c['GFLOP/s']:.1f} | {torch_gflops:.1f} | {c['peak_GFLOP/s']:.0f} |")
    print(f"torch {torch_env[60]['torch']}, {torch_env[60]['threads']} thread")


if __name__ == "__main__":
    {"ppo": ppo_table, "sac": sac_table}[sys.argv[1]](sys.argv[2])
