#include "leaderboard/zero_agent.h"

#include <algorithm>

namespace safegym::harness {

ZeroAgent::ZeroAgent(const Space& action_space) : action_(flat_size(action_space), 0.0) {
  if (const auto* box = std::get_if<Box>(&action_space)) {
    for (std::size_t i = 0; i < action_.size(); ++i) action_[i] = std::clamp(0.0, box->low[i], box->high[i]);
  }
}

}  // namespace safegym::harness
