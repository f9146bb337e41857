#include "harness/zero_agent.h"

#include <algorithm>

namespace safegym::harness {

ZeroAgent::ZeroAgent(const Space& action_space) : action_(flat_size(action_space), 0.0) {
  if (const auto* box = std::get_if<Box>(&action_space)) {
    for (std::size_t i = 0; i < action_.size(); ++i) action_[i] = std::clamp(0.0, box->low[i], box->high[i]);
  }
}

std::span<const double> ZeroAgent::act_batch(std::span<const double>, int num_envs, ActMode) {
  if (actions_.size() != action_.size() * static_cast<std::size_t>(num_envs)) {
    actions_.clear();
    for (int i = 0; i < num_envs; ++i) actions_.insert(actions_.end(), action_.begin(), action_.end());
  }
  return actions_;
}

}  // namespace safegym::harness
