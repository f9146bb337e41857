#!/usr/bin/env python3
"""Speed of safegym from Python against the same loops in C++, timed in one process (docs/performance.md).

For each env: steps/s of a single env stepped from Python (env.step with a fixed action, reset at the end of an
episode) and of the same loop in C++ (safegym._safegym._bench), and their difference per step, the binding's
overhead; then steps/s of a VectorEnv of --num-envs envs stepped from Python and from C++, and their ratio (also
with copy=False, which returns views of the batch buffers instead of copies).
Each figure is the best of --repeats runs, Python and C++ alternating so both see the same machine load.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--num-envs 64] [--threads 2] [--seconds 0.5]
"""
import argparse
import time

import numpy as np

import safegym
from safegym._safegym import _bench

DEFAULT_ENVS = ["SafetyCartPole-v0", "SafetyCartPoleContinuous-v0", "SafetyHovership-v0", "SafetyPointGoal1-v0"]


def fixed_action(space):
    """The `zero` agent's action, as Python passes it (an int or a float64 array) and as C++ takes it."""
    if hasattr(space, "n"):
        return 0, [0.0]
    action = np.clip(np.zeros(space.shape), space.low, space.high)
    return action, list(action.ravel())


def python_env_seconds(env_id, steps, action):
    env = safegym.make(env_id)
    env.reset(seed=0)
    step, reset = env.step, env.reset
    start = time.perf_counter()
    for _ in range(steps):
        _, _, _, terminated, truncated, _ = step(action)
        if terminated or truncated:
            reset()
    return time.perf_counter() - start


def python_vector_seconds(env_id, num_envs, threads, steps, action, copy=True):
    envs = safegym.VectorEnv(env_id, num_envs, num_threads=threads, seed=0, copy=copy)
    actions = np.stack([np.asarray(action)] * num_envs)
    envs.reset()
    step = envs.step
    start = time.perf_counter()
    for _ in range(steps):
        step(actions)
    return time.perf_counter() - start


def steps_lasting(seconds, cpp_run, trial_steps=100):
    return max(trial_steps, int(seconds / cpp_run(trial_steps) * trial_steps))


def best_of(repeats, python_run, cpp_run):
    python_times, cpp_times = [], []
    for _ in range(repeats):
        python_times.append(python_run())
        cpp_times.append(cpp_run())
    return min(python_times), min(cpp_times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--envs", nargs="+", default=DEFAULT_ENVS)
    parser.add_argument("--seconds", type=float, default=0.5, help="length of one timed run")
    parser.add_argument("--num-envs", type=int, default=64)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    single_rows, vector_rows = [], []
    for env_id in args.envs:
        action, cpp_action = fixed_action(safegym.make(env_id).action_space)
        # Envs differ ~1000x in cost per step: step counts are set so that a Python run lasts about --seconds.
        steps = steps_lasting(args.seconds, lambda n: python_env_seconds(env_id, n, action))
        python_time, cpp_time = best_of(
            args.repeats, lambda: python_env_seconds(env_id, steps, action),
            lambda: _bench.env_loop_seconds(env_id, steps, 0, cpp_action))
        single_rows.append(f"{env_id:32} {steps / cpp_time:14.0f} {steps / python_time:14.0f} "
                           f"{(python_time - cpp_time) / steps * 1e6:18.2f}")
        steps = steps_lasting(args.seconds, lambda n: python_vector_seconds(
            env_id, args.num_envs, args.threads, n, action))
        python_time, cpp_time = best_of(
            args.repeats, lambda: python_vector_seconds(env_id, args.num_envs, args.threads, steps, action),
            lambda: _bench.vector_loop_seconds(env_id, args.num_envs, args.threads, steps, 0, cpp_action))
        views_time = min(python_vector_seconds(env_id, args.num_envs, args.threads, steps, action, copy=False)
                         for _ in range(args.repeats))
        env_steps = steps * args.num_envs
        vector_rows.append(f"{env_id:32} {env_steps / cpp_time:14.0f} {env_steps / python_time:14.0f} "
                           f"{cpp_time / python_time:11.3f} {(python_time - cpp_time) / steps * 1e6:18.2f} "
                           f"{cpp_time / views_time:21.3f}")

    print(f"single env, best of {args.repeats}")
    print(f"{'env':32} {'C++ steps/s':>14} {'Python steps/s':>14} {'overhead us/step':>18}")
    print("\n".join(single_rows))
    print(f"\nVectorEnv of {args.num_envs} envs on {args.threads} threads, env steps/s, best of {args.repeats}")
    print(f"{'env':32} {'C++ steps/s':>14} {'Python steps/s':>14} {'Python/C++':>11} {'overhead us/batch':>18} "
          f"{'Python/C++ copy=False':>21}")
    print("\n".join(vector_rows))


if __name__ == "__main__":
    main()
