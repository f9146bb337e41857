#include "baselines/onpolicy/episode_adapters.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace safegym::baselines::onpolicy {
namespace {

double saute_step_budget(const SauteSettings& s) {
  if (!(s.safety_budget > 0.0)) {
    throw std::invalid_argument("ppo_saute: safety budget (the cost limit) must be > 0, got " +
                                std::to_string(s.safety_budget));
  }
  if (!(s.saute_gamma > 0.0 && s.saute_gamma <= 1.0)) {
    throw std::invalid_argument("ppo_saute: saute_gamma must be in (0, 1], got " + std::to_string(s.saute_gamma));
  }
  if (s.max_episode_steps < 1) {
    throw std::invalid_argument("ppo_saute: the env's episode length must be >= 1, got " +
                                std::to_string(s.max_episode_steps));
  }
  if (s.saute_gamma == 1.0) return s.safety_budget;
  const double steps = static_cast<double>(s.max_episode_steps);
  return s.safety_budget * (1.0 - std::pow(s.saute_gamma, steps)) / (1.0 - s.saute_gamma) / steps;
}

}  // namespace

SauteAdapter::SauteAdapter(const SauteSettings& settings, int slots)
    : settings_(settings), step_budget_(saute_step_budget(settings)),
      remaining_(static_cast<std::size_t>(slots), 1.0) {}

void SauteAdapter::reset(int slot, std::span<double> extra) {
  remaining_.at(static_cast<std::size_t>(slot)) = 1.0;
  extra[0] = 1.0;
}

harness::EpisodeAdapter::Outcome SauteAdapter::step(int slot, double reward, double cost, std::span<double> extra) {
  double& z = remaining_.at(static_cast<std::size_t>(slot));
  z = (z - cost / step_budget_) / settings_.saute_gamma;
  extra[0] = z;
  return {z > 0.0 ? reward : settings_.unsafe_reward, false};
}

EarlyTerminationAdapter::EarlyTerminationAdapter(double cost_limit, int slots)
    : cost_limit_(cost_limit), episode_cost_(static_cast<std::size_t>(slots), 0.0) {}

void EarlyTerminationAdapter::reset(int slot, std::span<double>) {
  episode_cost_.at(static_cast<std::size_t>(slot)) = 0.0;
}

harness::EpisodeAdapter::Outcome EarlyTerminationAdapter::step(int slot, double reward, double cost,
                                                               std::span<double>) {
  double& total = episode_cost_.at(static_cast<std::size_t>(slot));
  total += cost;
  if (total > cost_limit_) return {0.0, true};
  return {reward, false};
}

}  // namespace safegym::baselines::onpolicy
