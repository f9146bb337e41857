// The episode adapters of OmniSafe's adapter-based methods (harness/episode_adapter.h says how the harness applies
// them):
//   SauteAdapter            Saute RL (Sootla et al. 2022): the remaining budget z appended to the observation, 1 at
//                           each episode's start; after a step with cost c, z <- (z - c / B) / gamma_s, and once z <= 0
//                           the reward is replaced by unsafe_reward. B is the safety budget per step of a discounted
//                           episode, d (1 - gamma_s^T) / ((1 - gamma_s) T) with T the episode length (d for gamma_s 1).
//   EarlyTerminationAdapter the episode ends (terminated, reward 0 on that step) once its cost passes d.
// Where OmniSafe's adapters differ (z reset only on termination, not truncation; the early-termination count reset
// only by a cut, so costs carry over between episodes), these reset at every episode's start, as the methods define.
#pragma once

#include <vector>

#include "harness/episode_adapter.h"

namespace safegym::baselines::onpolicy {

struct SauteSettings {
  double safety_budget = 25.0;    // d
  double saute_gamma = 0.9997;
  double unsafe_reward = -0.1;
  int max_episode_steps = 1000;   // T
};

class SauteAdapter : public harness::EpisodeAdapter {
 public:
  SauteAdapter(const SauteSettings& settings, int slots);
  std::size_t extra_observation_size() const override { return 1; }
  void reset(int slot, std::span<double> extra) override;
  Outcome step(int slot, double reward, double cost, std::span<double> extra) override;
  // B, the budget z is measured in.
  double step_budget() const { return step_budget_; }

 private:
  SauteSettings settings_;
  double step_budget_;
  std::vector<double> remaining_;  // z per slot
};

class EarlyTerminationAdapter : public harness::EpisodeAdapter {
 public:
  EarlyTerminationAdapter(double cost_limit, int slots);
  std::size_t extra_observation_size() const override { return 0; }
  void reset(int slot, std::span<double> extra) override;
  Outcome step(int slot, double reward, double cost, std::span<double> extra) override;

 private:
  double cost_limit_;
  std::vector<double> episode_cost_;  // per slot
};

}  // namespace safegym::baselines::onpolicy
