#include "leaderboard/random_agent.h"

namespace safegym::harness {

RandomAgent::RandomAgent(const Space& action_space, std::uint64_t seed)
    : action_space_(action_space), rng_(seed ^ kAgentSeedSalt), action_(flat_size(action_space), 0.0) {}

std::span<const double> RandomAgent::act(std::span<const double>, ActMode) {
  sample(action_space_, rng_, action_);
  return action_;
}

void RandomAgent::save(StateWriter& out) const {
  FixedPolicyAgent::save(out);
  out.write_rng(rng_);
}

void RandomAgent::load(StateReader& in) {
  FixedPolicyAgent::load(in);
  in.read_rng(rng_);
}

}  // namespace safegym::harness
