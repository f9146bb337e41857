#!/usr/bin/env python3
"""Print the table of a bench_envs JSON result: per env, env steps/s, raw-physics steps/s of the same model,
their ratio (the fraction of the raw physics speed the env keeps), mean episode length and reset time.
Every figure is per CPU second of the benchmark thread (Google Benchmark's rates use CPU time), which other
load on a shared machine disturbs less than wall time.

Usage: benchmark_table.py RESULT.json
"""
import json
import sys


def results_by_name(benchmarks):
    """Each benchmark's result: the median aggregate when repetitions were run, else the single run."""
    results = {}
    for entry in benchmarks:
        name = entry["run_name"]
        if entry.get("run_type") == "aggregate":
            if entry["aggregate_name"] == "median":
                results[name] = entry
        else:
            results.setdefault(name, entry)
    return results


def cpu_nanoseconds(entry):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[entry["time_unit"]]
    return entry["cpu_time"] * scale


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip())
    with open(sys.argv[1]) as file:
        document = json.load(file)
    context = document["context"]
    results = results_by_name(document["benchmarks"])
    variations = {entry["run_name"]: entry["cpu_time"] for entry in document["benchmarks"]
                  if entry.get("aggregate_name") == "cv"}
    env_ids = sorted(name.split("/", 1)[1] for name in results if name.startswith("env_step/"))

    print(f"{context['date']}  {context['num_cpus']} CPUs at {context['mhz_per_cpu']} MHz  "
          f"{context.get('safegym_compiler', '?')}  {context.get('safegym_build_type', '?')}")
    print()
    print("| env | env steps/s | raw physics steps/s | env / physics | mean episode steps | reset (ns) |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for env_id in env_ids:
        step = results[f"env_step/{env_id}"]
        env_rate = step["env_steps/s"]
        physics = results.get(f"physics/{env_id}")
        physics_rate = f"{physics['physics_steps/s']:,.0f}" if physics else "-"
        ratio = f"{env_rate / physics['physics_steps/s']:.3f}" if physics else "-"
        episode = f"{env_rate / step['episodes/s']:.1f}" if step["episodes/s"] > 0 else "-"
        reset = results.get(f"env_reset/{env_id}")
        reset_time = f"{cpu_nanoseconds(reset):.1f}" if reset else "-"
        print(f"| {env_id} | {env_rate:,.0f} | {physics_rate} | {ratio} | {episode} | {reset_time} |")
    if variations:
        # A machine that changes speed during the run shows as repetitions that disagree.
        name, variation = max(variations.items(), key=lambda item: item[1])
        print()
        print(f"Largest variation between repetitions (coefficient of variation of CPU time): {variation:.1%} ({name})")


if __name__ == "__main__":
    main()
