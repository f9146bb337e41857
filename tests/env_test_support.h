// Shared by the env family tests: playing a random agent.
#pragma once

#include <cstdint>
#include <vector>

#include <safegym/safegym.h>

namespace safegym::env_test {

// Plays `episodes` episodes of uniformly random actions drawn with `action_seed`: the first reset is reset(first_seed),
// later ones continue the env's stream. Returns the total cost; `on_step` sees every step.
template <typename OnStep>
double random_agent_cost(Env& env, std::uint64_t action_seed, std::uint64_t first_seed, int episodes, OnStep on_step) {
  Rng action_rng(action_seed);
  std::vector<double> action(flat_size(env.action_space()));
  double cost = 0.0;
  env.reset(first_seed);
  for (int episode = 0; episode < episodes; ++episode) {
    if (episode > 0) env.reset();
    for (bool ended = false; !ended;) {
      sample(env.action_space(), action_rng, action);
      const Step step = env.step(action);
      on_step(step);
      cost += step.cost;
      ended = step.terminated || step.truncated;
    }
  }
  return cost;
}

inline double random_agent_cost(Env& env, std::uint64_t action_seed, std::uint64_t first_seed, int episodes) {
  return random_agent_cost(env, action_seed, first_seed, episodes, [](const Step&) {});
}

}  // namespace safegym::env_test
