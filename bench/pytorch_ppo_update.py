#!/usr/bin/python3
"""The PPO pass of bench/bench_nn.cc in PyTorch, for comparison: one pass over a synthetic 20000-sample epoch in
shuffled minibatches of 64, single-threaded, float32. Per minibatch, in the order of baselines/onpolicy/ppo_update.cc:
one Adam step of each critic on MSE + 0.001 * sum(W^2), then one of the actor on the clipped surrogate; every step
clips the gradient norm to 40. The pass starts with the old distribution over the epoch and ends with the mean KL.

Prints one JSON line per observation size: the median wall and CPU milliseconds per pass.
Run with Debian's torch: /usr/bin/python3 bench/pytorch_ppo_update.py [--passes N]
"""
import argparse
import json
import math
import statistics
import time

import torch

EPOCH_SAMPLES = 20000
ACTION_SIZE = 2
HIDDEN = 64
MINIBATCH = 64
CLIP_RATIO = 0.2
MAX_GRAD_NORM = 40.0
CRITIC_L2 = 0.001
LEARNING_RATE = 3e-4


def mlp(input_size, output_size):
    return torch.nn.Sequential(
        torch.nn.Linear(input_size, HIDDEN), torch.nn.Tanh(),
        torch.nn.Linear(HIDDEN, HIDDEN), torch.nn.Tanh(),
        torch.nn.Linear(HIDDEN, output_size))


class Workload:
    def __init__(self, observation_size):
        torch.manual_seed(2026)
        self.actor = mlp(observation_size, ACTION_SIZE)
        self.log_std = torch.nn.Parameter(torch.full((ACTION_SIZE,), -0.5))
        self.critics = [mlp(observation_size, 1), mlp(observation_size, 1)]
        self.actor_parameters = list(self.actor.parameters()) + [self.log_std]
        self.actor_optimizer = torch.optim.Adam(self.actor_parameters, lr=LEARNING_RATE)
        self.critic_optimizers = [torch.optim.Adam(c.parameters(), lr=LEARNING_RATE) for c in self.critics]
        self.observations = torch.randn(EPOCH_SAMPLES, observation_size)
        self.actions = torch.randn(EPOCH_SAMPLES, ACTION_SIZE)
        with torch.no_grad():
            self.log_probs = self.log_prob(self.observations, self.actions)
        self.returns = [torch.randn(EPOCH_SAMPLES), torch.randn(EPOCH_SAMPLES)]
        self.advantages = torch.randn(EPOCH_SAMPLES)

    def log_prob(self, observations, actions):
        mean = self.actor(observations)
        z = (actions - mean) * torch.exp(-self.log_std)
        return (-0.5 * z.pow(2) - self.log_std - 0.5 * math.log(2 * math.pi)).sum(-1)

    def mean_kl(self, old_mean, old_log_std, observations):
        mean = self.actor(observations)
        kl = (self.log_std - old_log_std
              + (torch.exp(2 * old_log_std) + (old_mean - mean).pow(2)) / (2 * torch.exp(2 * self.log_std)) - 0.5)
        return kl.sum(-1).mean()

    def critic_step(self, critic, optimizer, observations, targets):
        optimizer.zero_grad()
        loss = (critic(observations).squeeze(-1) - targets).pow(2).mean()
        loss = loss + CRITIC_L2 * sum(p.pow(2).sum() for name, p in critic.named_parameters() if "weight" in name)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(critic.parameters(), MAX_GRAD_NORM)
        optimizer.step()

    def one_pass(self):
        with torch.no_grad():
            old_mean = self.actor(self.observations)
            old_log_std = self.log_std.detach().clone()
        order = torch.randperm(EPOCH_SAMPLES)
        for begin in range(0, EPOCH_SAMPLES, MINIBATCH):
            index = order[begin:begin + MINIBATCH]
            observations = self.observations[index]
            for critic, optimizer, returns in zip(self.critics, self.critic_optimizers, self.returns):
                self.critic_step(critic, optimizer, observations, returns[index])
            self.actor_optimizer.zero_grad()
            ratio = torch.exp(self.log_prob(observations, self.actions[index]) - self.log_probs[index])
            advantages = self.advantages[index]
            loss = -torch.min(ratio * advantages,
                              torch.clamp(ratio, 1 - CLIP_RATIO, 1 + CLIP_RATIO) * advantages).mean()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(self.actor_parameters, MAX_GRAD_NORM)
            self.actor_optimizer.step()
        with torch.no_grad():
            return self.mean_kl(old_mean, old_log_std, self.observations).item()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--passes", type=int, default=3, help="timed passes per size (after one warm-up pass)")
    args = parser.parse_args()
    torch.set_num_threads(1)
    for observation_size in (60, 4):
        workload = Workload(observation_size)
        workload.one_pass()
        wall, cpu = [], []
        for _ in range(args.passes):
            wall_start, cpu_start = time.perf_counter(), time.process_time()
            workload.one_pass()
            wall.append(1e3 * (time.perf_counter() - wall_start))
            cpu.append(1e3 * (time.process_time() - cpu_start))
        print(json.dumps({"obs": observation_size, "wall_ms_per_pass": statistics.median(wall),
                          "cpu_ms_per_pass": statistics.median(cpu), "torch": torch.__version__,
                          "threads": torch.get_num_threads()}), flush=True)


if __name__ == "__main__":
    main()
