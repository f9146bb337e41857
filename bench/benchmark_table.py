#!/usr/bin/env python3
"""Print the tables of bench_envs and bench_vector JSON results.

Env table, per env: env steps/s (random play, resets included as an agent pays them), raw-physics steps/s of
the same model over the same actions and resets (the resets' time, measured by env_reset, subtracted), their
ratio (the fraction of the raw physics speed the env keeps), reset time and heap bytes per instance. These are
per CPU second of the benchmark thread, which other load on a shared machine disturbs less than wall time.

Vector table, per (env, num_envs): env steps per wall-clock second of a plain loop over env.step(), of
VectorEnv's synchronous step() and of asynchronous send()/recv() on 1 and 2 threads, and the ratios the
targets are stated in.

Usage: benchmark_table.py ENVS.json [VECTOR.json]
"""
import json
import sys


def base_name(run_name):
    """The name a benchmark was registered with, without the suffixes its settings add."""
    for suffix in ("/real_time", "/iterations:1"):
        run_name = run_name.removesuffix(suffix)
    return run_name


def results_by_name(benchmarks):
    """Each benchmark's result: the median aggregate when repetitions were run, else the single run."""
    results = {}
    for entry in benchmarks:
        name = base_name(entry["run_name"])
        if entry.get("run_type") == "aggregate":
            if entry["aggregate_name"] == "median":
                results[name] = entry
        else:
            results.setdefault(name, entry)
    return results


def nanoseconds(entry, key):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[entry["time_unit"]]
    return entry[key] * scale


def largest_variation(benchmarks):
    variations = {entry["run_name"]: entry["cpu_time"] for entry in benchmarks if entry.get("aggregate_name") == "cv"}
    if variations:
        name, variation = max(variations.items(), key=lambda item: item[1])
        print()
        print(f"Largest variation between repetitions (coefficient of variation of time): {variation:.1%} ({name})")


def print_context(context):
    print(f"{context['date']}  {context['num_cpus']} CPUs at {context['mhz_per_cpu']} MHz  "
          f"{context.get('safegym_compiler', '?')}  {context.get('safegym_build_type', '?')}  "
          f"load average {context.get('load_avg', '?')}")
    print()


def env_table(document):
    results = results_by_name(document["benchmarks"])
    env_ids = sorted(name.split("/", 1)[1] for name in results if name.startswith("env_step/"))
    print_context(document["context"])
    print("| env | env steps/s | raw physics steps/s | env / physics | reset (ns) | heap per env (KiB) |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for env_id in env_ids:
        step = results[f"env_step/{env_id}"]
        env_rate = step["env_steps/s"]
        reset = results.get(f"env_reset/{env_id}")
        reset_ns = nanoseconds(reset, "cpu_time") if reset else None
        physics = results.get(f"physics/{env_id}")
        physics_rate = ratio = "-"
        if physics and reset_ns is not None:
            step_ns = 1e9 / physics["physics_steps/s"] - physics["resets_per_step"] * reset_ns
            physics_rate = f"{1e9 / step_ns:,.0f}"
            ratio = f"{env_rate * step_ns / 1e9:.3f}"
        memory = results.get(f"memory/{env_id}")
        heap = f"{memory['heap_bytes_per_env'] / 1024:,.1f}" if memory else "-"
        reset_text = f"{reset_ns:,.1f}" if reset_ns is not None else "-"
        print(f"| {env_id} | {env_rate:,.0f} | {physics_rate} | {ratio} | {reset_text} | {heap} |")
    largest_variation(document["benchmarks"])


def vector_table(document):
    results = results_by_name(document["benchmarks"])
    cases = sorted({name.split("/", 1)[1] for name in results if name.startswith("plain_loop/")})
    print()
    print_context(document["context"])
    print("| env | num_envs | plain loop | sync 1 thr | sync 2 thr | async 1 thr | async 2 thr | "
          "sync 1 thr / loop | sync 2 / 1 thr | async 2 / 1 thr |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for case in cases:
        env_id, num_envs = case.rsplit("/", 1)
        rate = {"loop": results[f"plain_loop/{case}"]["env_steps/s"]}
        for mode in ("sync", "async"):
            for threads in (1, 2):
                entry = results.get(f"vector_{mode}/{case}/threads:{threads}")
                rate[(mode, threads)] = entry["env_steps/s"] if entry else float("nan")
        print(f"| {env_id} | {num_envs} | {rate['loop']:,.0f} | {rate[('sync', 1)]:,.0f} | {rate[('sync', 2)]:,.0f} | "
              f"{rate[('async', 1)]:,.0f} | {rate[('async', 2)]:,.0f} | {rate[('sync', 1)] / rate['loop']:.3f} | "
              f"{rate[('sync', 2)] / rate[('sync', 1)]:.2f} | {rate[('async', 2)] / rate[('async', 1)]:.2f} |")
    largest_variation(document["benchmarks"])


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.strip())
    with open(sys.argv[1]) as file:
        env_table(json.load(file))
    if len(sys.argv) == 3:
        with open(sys.argv[2]) as file:
            vector_table(json.load(file))


if __name__ == "__main__":
    main()
