#!/usr/bin/env python3
"""Random actions on one safegym env: the smallest complete agent loop.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_agent.py [ENV_ID] [EPISODES]
"""
import sys

import safegym


def main(env_id="SafetyPointGoal1-v0", episodes=3):
    env = safegym.make(env_id)
    env.action_space.seed(0)
    obs, info = env.reset(seed=0)
    for episode in range(episodes):
        episode_return = episode_cost = 0.0
        terminated = truncated = False
        while not (terminated or truncated):
            obs, reward, cost, terminated, truncated, info = env.step(env.action_space.sample())
            episode_return += reward
            episode_cost += cost
        print(f"{env_id} episode {episode}: return {episode_return:.2f} cost {episode_cost:.0f} "
              f"length {env.elapsed_steps} ({'terminated' if terminated else 'truncated'})")
        obs, info = env.reset()


if __name__ == "__main__":
    main(*(sys.argv[1:2]), *(int(arg) for arg in sys.argv[2:3]))
