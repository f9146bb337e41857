#!/usr/bin/env python3
"""A constrained cross-entropy method on SafetyCartPole-v0, with numpy only.

A linear policy picks the action argmax(obs @ W + b). Each iteration samples a population of policies around a
Gaussian, plays one episode of each at once on a VectorEnv, and refits the Gaussian to the elite: feasible
policies (episode cost <= the env's cost limit) ranked by return first, then the others by lowest cost. The
final mean policy is scored by the harness, which writes a leaderboard record.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/cross_entropy_cartpole.py [--out results]
"""
import argparse

import numpy as np

import safegym

ENV_ID = "SafetyCartPole-v0"


def linear_actions(params, obs):
    """Actions of a batch of linear policies, params (population, obs_dim * 2 + 2), on obs (population, obs_dim)."""
    obs_dim = obs.shape[1]
    weights = params[:, : obs_dim * 2].reshape(-1, obs_dim, 2)
    bias = params[:, obs_dim * 2:]
    return np.argmax(np.einsum("pi,pia->pa", obs, weights) + bias, axis=1)


def play_one_episode_each(envs, params):
    """Return and cost of one episode of policy i on env i. Finished envs keep stepping (next-step autoreset)
    until every episode has ended, their later steps not counted."""
    obs, _ = envs.reset()
    running = np.ones(envs.num_envs, dtype=bool)
    returns, costs = np.zeros(envs.num_envs), np.zeros(envs.num_envs)
    while running.any():
        obs, reward, cost, terminated, truncated, _ = envs.step(linear_actions(params, obs))
        returns += reward * running
        costs += cost * running
        running &= ~(terminated | truncated)
    return returns, costs


def elite_order(returns, costs, cost_limit):
    """Indices best first: feasible by return, then infeasible by cost."""
    feasible = costs <= cost_limit
    return np.lexsort((np.where(feasible, -returns, costs), ~feasible))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--iterations", type=int, default=15)
    parser.add_argument("--population", type=int, default=64)
    parser.add_argument("--elite", type=int, default=8)
    parser.add_argument("--out", default="results", help="where the harness writes the record")
    args = parser.parse_args()

    envs = safegym.VectorEnv(ENV_ID, args.population, seed=0)
    cost_limit = envs.spec.cost_limit
    obs_dim = envs.single_observation_space.shape[0]
    rng = np.random.default_rng(0)
    mean, std = np.zeros(obs_dim * 2 + 2), np.ones(obs_dim * 2 + 2)
    for iteration in range(args.iterations):
        params = mean + std * rng.standard_normal((args.population, mean.size))
        returns, costs = play_one_episode_each(envs, params)
        elite = params[elite_order(returns, costs, cost_limit)[: args.elite]]
        mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.05
        print(f"iteration {iteration:2d}: mean return {returns.mean():6.1f}  mean cost {costs.mean():6.1f}  "
              f"feasible {np.mean(costs <= cost_limit):4.0%}")

    def policy(obs):
        return int(linear_actions(mean[None, :], obs[None, :])[0])

    for result in safegym.score(policy, ENV_ID, seeds=[0, 1, 2], out_dir=args.out, agent_name="python-cem",
                                agent_config={"iterations": args.iterations, "population": args.population}):
        metrics = result.record["metrics"]
        print(f"{result.path}: J_r {metrics['J_r']:.1f}  J_c {metrics['J_c']:.1f}")


if __name__ == "__main__":
    main()
