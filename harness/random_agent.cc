#include "harness/random_agent.h"

#include <algorithm>

namespace safegym::harness {

RandomAgent::RandomAgent(const Space& action_space, std::uint64_t seed)
    : action_space_(action_space), rng_(seed ^ kAgentSeedSalt), action_(flat_size(action_space), 0.0) {}

std::span<const double> RandomAgent::act_batch(std::span<const double>, int num_envs, ActMode) {
  // Row by row from the one stream: one env draws exactly what a batch's first row would.
  actions_.resize(action_.size() * static_cast<std::size_t>(num_envs));
  for (int i = 0; i < num_envs; ++i) {
    sample(action_space_, rng_, action_);
    std::copy(action_.begin(), action_.end(), actions_.begin() + static_cast<std::ptrdiff_t>(i * action_.size()));
  }
  return actions_;
}

void RandomAgent::serialize(StateArchive& archive) {
  FixedPolicyAgent::serialize(archive);
  archive.rng(rng_);
}

}  // namespace safegym::harness
