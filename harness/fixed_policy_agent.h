// Base of agents that never learn (random, zero): observe() ignores the transition, and the saved state is the
// agent's name and config, which load() checks.
#pragma once

#include "harness/agent.h"

namespace safegym::harness {

class FixedPolicyAgent : public Agent {
 public:
  void observe_batch(const TransitionBatch&) override {}
  // The name and config; loading throws std::runtime_error naming the source if they are another agent's.
  void serialize(StateArchive& archive) override;
};

}  // namespace safegym::harness
