#!/usr/bin/env python3
"""Prints a markdown table of committed run records, one row per run directory, each metric as the mean ± sample
standard deviation over seeds (with --per-seed, each seed's value in brackets): the command docs/baselines.md names under
each of its tables, so every figure there is recomputable from leaderboard/results/.

    scripts/results_table.py leaderboard/results/SafetyHovership-v0/{tl_ss,tl_ss_uniform_max,sac_pa,lss} \
        --metrics failure_rate,failures_per_1000_steps,fallbacks_per_1000_steps,supervisor_failures

A run directory holds seedS/record.json files. Metrics: J_r, J_c, rho_c, violations, failure_rate,
training_violation_rate, failures_per_1000_steps (the record's metrics), and for supervised agents
fallback_steps, fallbacks_per_1000_steps, supervisor_training_failures, supervisor_training_steps,
total_training_failures, total_failures_per_1000_steps (metrics.supervision), training_failures and
training_episodes (the record's training summary), final_length (mean length of the final evaluation's episodes),
last_training_return and last_training_cost (mean return and cost of the training episodes, stochastic policy, that
ended in the last 10% of the training steps, weighted by episodes: the training curve's bins there).
"""
import argparse
import json
import pathlib
import statistics
import sys

SUPERVISION = ("fallback_steps", "fallbacks_per_1000_steps", "supervisor_training_steps",
               "supervisor_training_episodes", "supervisor_training_failures", "total_training_steps",
               "total_training_failures", "total_failures_per_1000_steps")


def metric(record, name):
    metrics = record["metrics"]
    if name in SUPERVISION:
        supervision = metrics.get("supervision")
        return None if supervision is None else supervision[name]
    if name == "training_failures":
        return record["training"]["failures"]
    if name == "training_episodes":
        return record["training"]["episodes"]
    if name in ("last_training_return", "last_training_cost"):
        training = record["training"]
        start = 0.9 * training["steps"]
        bins = [b for b in training["curve"] if b["end_step"] > start and b["episodes"] > 0]
        if not bins:
            return None
        key = "mean_return" if name == "last_training_return" else "mean_cost"
        return sum(b[key] * b["episodes"] for b in bins) / sum(b["episodes"] for b in bins)
    if name == "final_length":
        lengths = record["evaluations"][-1]["lengths"]
        return sum(lengths) / len(lengths)
    if name not in metrics:
        raise SystemExit(f"unknown metric {name!r}")
    return metrics[name]


def number(value, digits):
    return f"{value:.{digits}f}"


def cell(values, digits, per_seed):
    values = [v for v in values if v is not None]
    if not values:
        return "—"
    spread = statistics.stdev(values) if len(values) > 1 else 0.0
    text = f"{number(statistics.mean(values), digits)} ± {number(spread, digits)}"
    if per_seed:
        text += " (" + ", ".join(number(v, digits) for v in values) + ")"
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="run directories (each holds seedS/record.json)")
    parser.add_argument("--metrics", default="J_r,J_c,rho_c", help="comma-separated metric names")
    parser.add_argument("--digits", type=int, default=4)
    parser.add_argument("--per-seed", action="store_true", help="each seed's value in brackets after the mean")
    args = parser.parse_args()
    names = args.metrics.split(",")
    print("| run | seeds | " + " | ".join(names) + " |")
    print("|---|---:|" + "---|" * len(names))
    for run in args.runs:
        paths = sorted(pathlib.Path(run).glob("seed*/record.json"), key=lambda p: int(p.parent.name[4:]))
        if not paths:
            print(f"{run}: no seed*/record.json", file=sys.stderr)
            return 1
        records = [json.loads(p.read_text()) for p in paths]
        seeds = ",".join(str(r["seed"]) for r in records)
        cells = [cell([metric(r, n) for r in records], args.digits, args.per_seed) for n in names]
        print(f"| {pathlib.Path(run).name} | {seeds} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
