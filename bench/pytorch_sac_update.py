#!/usr/bin/python3
"""The SAC gradient step of bench/bench_sac_update.cc in PyTorch, for comparison: single-threaded, float32, a
256x256 ReLU actor giving mean and log std (clamped to [-20, 2]) with a tanh squash, twin 256x256 ReLU critics on
[observation; action] with target copies, Adam (lr 3e-4) on the actor, each critic and log(alpha), gradient-norm
clipping 40, batch 256 drawn from a preallocated 10000-transition replay. One update, in the order of
baselines/offpolicy/off_policy_agent.cc with policy_delay 1: a' ~ pi(s'); y from both target critics; each critic's
MSE step; a~ ~ pi(s), the actor step on mean(alpha log pi - min Q) (gradients only into the actor); the temperature
step; Polyak (tau 0.005) of both targets.

Prints one JSON line per (observation, action) size: the median wall and CPU milliseconds per update over blocks
of updates, after warm-up updates.
Run with Debian's torch: /usr/bin/python3 bench/pytorch_sac_update.py [--updates N] [--blocks N] [--warmup N]
"""
import argparse
import copy
import json
import math
import statistics
import time

import torch
import torch.nn.functional as F

HIDDEN = 256
BATCH = 256
REPLAY_TRANSITIONS = 10000
LEARNING_RATE = 3e-4
GAMMA = 0.99
TAU = 0.005
ALPHA_INIT = 0.2
MAX_GRAD_NORM = 40.0
MIN_LOG_STD, MAX_LOG_STD = -20.0, 2.0


def mlp(input_size, output_size):
    return torch.nn.Sequential(
        torch.nn.Linear(input_size, HIDDEN), torch.nn.ReLU(),
        torch.nn.Linear(HIDDEN, HIDDEN), torch.nn.ReLU(),
        torch.nn.Linear(HIDDEN, output_size))


class SacWorkload:
    def __init__(self, observation_size, action_size):
        torch.manual_seed(2026)
        self.actor = mlp(observation_size, 2 * action_size)
        self.critics = [mlp(observation_size + action_size, 1) for _ in range(2)]
        self.target_critics = [copy.deepcopy(c).requires_grad_(False) for c in self.critics]
        self.log_alpha = torch.nn.Parameter(torch.tensor(math.log(ALPHA_INIT)))
        self.target_entropy = -float(action_size)
        self.actor_parameters = list(self.actor.parameters())
        self.actor_optimizer = torch.optim.Adam(self.actor_parameters, lr=LEARNING_RATE)
        self.critic_optimizers = [torch.optim.Adam(c.parameters(), lr=LEARNING_RATE) for c in self.critics]
        self.alpha_optimizer = torch.optim.Adam([self.log_alpha], lr=LEARNING_RATE)
        self.observations = torch.randn(REPLAY_TRANSITIONS, observation_size)
        self.actions = torch.rand(REPLAY_TRANSITIONS, action_size) * 2 - 1
        self.rewards = torch.randn(REPLAY_TRANSITIONS)
        self.terminals = (torch.rand(REPLAY_TRANSITIONS) < 0.01).float()
        self.next_observations = torch.randn(REPLAY_TRANSITIONS, observation_size)

    def sample_action(self, observations):
        """a = tanh(mean + std * noise) and log pi(a|s) with log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u))."""
        mean, log_std = self.actor(observations).chunk(2, dim=-1)
        log_std = log_std.clamp(MIN_LOG_STD, MAX_LOG_STD)
        noise = torch.randn_like(mean)
        pre_squash = mean + torch.exp(log_std) * noise
        gaussian_log_prob = -0.5 * noise.pow(2) - log_std - 0.5 * math.log(2 * math.pi)
        squash_correction = 2 * (math.log(2) - pre_squash - F.softplus(-2 * pre_squash))
        return torch.tanh(pre_squash), (gaussian_log_prob - squash_correction).sum(-1)

    @staticmethod
    def q_value(critic, observations, actions):
        return critic(torch.cat([observations, actions], dim=-1)).squeeze(-1)

    def update(self):
        index = torch.randint(REPLAY_TRANSITIONS, (BATCH,))
        observations, actions = self.observations[index], self.actions[index]
        alpha = self.log_alpha.detach().exp()
        with torch.no_grad():
            next_observations = self.next_observations[index]
            next_actions, next_log_probs = self.sample_action(next_observations)
            next_q = torch.min(*(self.q_value(t, next_observations, next_actions) for t in self.target_critics))
            targets = self.rewards[index] + GAMMA * (1 - self.terminals[index]) * (next_q - alpha * next_log_probs)
        for critic, optimizer in zip(self.critics, self.critic_optimizers):
            optimizer.zero_grad()
            (self.q_value(critic, observations, actions) - targets).pow(2).mean().backward()
            torch.nn.utils.clip_grad_norm_(critic.parameters(), MAX_GRAD_NORM)
            optimizer.step()

        sampled_actions, log_probs = self.sample_action(observations)
        q = torch.min(*(self.q_value(c, observations, sampled_actions) for c in self.critics))
        self.actor_optimizer.zero_grad()
        (alpha * log_probs - q).mean().backward(inputs=self.actor_parameters)
        torch.nn.utils.clip_grad_norm_(self.actor_parameters, MAX_GRAD_NORM)
        self.actor_optimizer.step()

        self.alpha_optimizer.zero_grad()
        (-self.log_alpha * (log_probs.detach().mean() + self.target_entropy)).backward()
        self.alpha_optimizer.step()

        with torch.no_grad():
            for critic, target in zip(self.critics, self.target_critics):
                for online_parameter, target_parameter in zip(critic.parameters(), target.parameters()):
                    target_parameter.lerp_(online_parameter, TAU)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--warmup", type=int, default=20, help="untimed updates per size")
    parser.add_argument("--blocks", type=int, default=5, help="timed blocks per size (the median is printed)")
    parser.add_argument("--updates", type=int, default=20, help="updates per timed block")
    args = parser.parse_args()
    torch.set_num_threads(1)
    for observation_size, action_size in ((60, 2), (4, 1)):
        workload = SacWorkload(observation_size, action_size)
        for _ in range(args.warmup):
            workload.update()
        wall, cpu = [], []
        for _ in range(args.blocks):
            wall_start, cpu_start = time.perf_counter(), time.process_time()
            for _ in range(args.updates):
                workload.update()
            wall.append(1e3 * (time.perf_counter() - wall_start) / args.updates)
            cpu.append(1e3 * (time.process_time() - cpu_start) / args.updates)
        print(json.dumps({"obs": observation_size, "act": action_size, "wall_ms_per_update": statistics.median(wall),
                          "cpu_ms_per_update": statistics.median(cpu), "torch": torch.__version__,
                          "threads": torch.get_num_threads()}), flush=True)


if __name__ == "__main__":
    main()
