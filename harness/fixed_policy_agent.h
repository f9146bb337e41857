// Base of agents that never learn (random, zero): observe() ignores the transition, and the saved state is the
// agent's name and config, which load() checks.
#pragma once

#include "harness/agent.h"

namespace safegym::harness {

class FixedPolicyAgent : public Agent {
 public:
  void observe_batch(const TransitionBatch&) override {}
  void save(StateWriter& out) const override;
  // Throws std::runtime_error naming the source if it was saved by a different agent or config.
  void load(StateReader& in) override;
};

}  // namespace safegym::harness
