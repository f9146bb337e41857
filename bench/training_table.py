#!/usr/bin/env python3
"""Prints bench_training's results as a table: env steps/s of each training run, its ratio to the raw 2-thread
VectorEnv of 16 envs measured in the same run, and where its time went.

    bench/training_table.py training.json
"""
import json
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    results = json.load(open(sys.argv[1]))["benchmarks"]
    raw = {b["name"]: b["env_steps/s"] for b in results if b["name"].startswith("bench_raw_vector")}
    reference = next((rate for name, rate in raw.items() if "/num_envs:16/threads:2" in name), None)
    for name, rate in raw.items():
        print(f"raw {name.split('/', 1)[1].split('/min_time')[0]}: {rate:,.0f} env steps/s")
    print()
    print("| agent | num_envs | threads | env steps/s | / raw 2-thread | env | act | update | eval |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for b in results:
        if not b["name"].startswith("bench_training"):
            continue
        agent = b["name"].split("/")[1]
        parts = dict(p.split(":") for p in b["name"].split("/")[1:] if ":" in p)
        ratio = f"{b['env_steps/s'] / reference:.2f}" if reference else "-"
        shares = " | ".join(f"{100 * b[k]:.0f}%" for k in ("env_share", "act_share", "update_share", "eval_share"))
        print(f"| {agent} | {parts['num_envs']} | {parts['threads']} | {b['env_steps/s']:,.0f} | {ratio} | {shares} |")


if __name__ == "__main__":
    main()
