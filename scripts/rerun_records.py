#!/usr/bin/env python3
"""Re-runs committed run records with `safegym train` and reports whether each reproduces exactly.

    scripts/rerun_records.py leaderboard/results/SafetyCartPole-v0 [--num-envs 1] [--threads 1] [--jobs 2]

Every record.json below the given folders is trained again from what it names (agent, config, env, seed and
protocol; --num-envs and --threads are passed on), into a scratch folder, and its evaluations, training summary and
metrics are compared with the committed ones value for value. With --reference-safegym OTHER, both programs
train each run and their records are compared with each other instead (two builds on the same runs). Prints one
line per record and a closing 'N passed, N failed' line; exits 1 if any record differs.
"""
import argparse
import concurrent.futures
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
COMPARED = ("evaluations", "training", "metrics")


def train(record, safegym, num_envs, threads, out):
    """Trains the run `record` names with `safegym` into `out`; returns its record, or an error message."""
    protocol = record["protocol"]
    config = out.with_suffix(".json")
    config.write_text(json.dumps(record["agent"]["config"]))
    command = [safegym, "train", record["agent"]["name"], record["env"]["full_id"], "--seed", str(record["seed"]),
               "--steps", str(protocol["steps"]), "--eval-every", str(protocol["eval_every"]),
               "--eval-episodes", str(protocol["eval_episodes"]), "--cost-limit", repr(protocol["cost_limit"]),
               "--config", str(config), "--out", str(out)]
    # Only when asked for: a program built before these flags existed is the reference of a comparison.
    if num_envs is not None:
        command += ["--num-envs", str(num_envs)]
    if threads is not None:
        command += ["--threads", str(threads)]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        return None, "train failed: " + (result.stderr.strip().splitlines() or ["?"])[-1]
    return json.loads((out / "record.json").read_text()), ""


def rerun(record_path, safegym, reference_safegym, num_envs, threads, scratch):
    record = json.loads(record_path.read_text())
    out = pathlib.Path(scratch) / str(abs(hash(str(record_path))))
    again, error = train(record, safegym, num_envs, threads, out)
    if again is None:
        return record_path, False, error
    if reference_safegym:
        record, error = train(record, reference_safegym, None, None, out.with_name(out.name + "_reference"))
        if record is None:
            return record_path, False, "reference " + error
    differing = [key for key in COMPARED if again[key] != record[key]]
    return record_path, not differing, "identical" if not differing else "differs in " + ", ".join(differing)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", type=pathlib.Path)
    parser.add_argument("--safegym", default=str(ROOT / "build" / "apps" / "safegym"))
    parser.add_argument("--reference-safegym", help="compare with what this program trains, not the committed record")
    parser.add_argument("--num-envs", type=int)
    parser.add_argument("--threads", type=int)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    records = sorted(path for folder in args.folders for path in folder.rglob("record.json"))
    if not records:
        sys.exit("rerun_records: no record.json below " + ", ".join(map(str, args.folders)))
    passed = failed = 0
    with tempfile.TemporaryDirectory() as scratch, concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        jobs = [pool.submit(rerun, path, args.safegym, args.reference_safegym, args.num_envs, args.threads,
                            scratch) for path in records]
        for job in jobs:
            path, same, what = job.result()
            passed, failed = passed + same, failed + (not same)
            print(f"{'ok  ' if same else 'DIFF'} {path.relative_to(ROOT) if path.is_absolute() else path}: {what}",
                  flush=True)
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
