// Projected PPO (EPFL 2021): PPO-clip on the reward advantage, each actor step followed by the projection of the
// parameters onto the half-space of the linearised cost constraint at the epoch's start (half_space_projection.h).
// When the epoch's policy already violates the constraint (c > 0), the fallback comes first: a step along the
// negative cost gradient onto the constraint's boundary; PPO's projected steps follow from there.
#pragma once

#include "baselines/onpolicy/on_policy_agent.h"

namespace safegym::baselines::onpolicy {

class PppoAgent : public OnPolicyAgent {
 public:
  PppoAgent(const harness::AgentContext& context, harness::Json config);
  // Whether the last update began with the fallback step, and the linearised constraint's value after it.
  bool last_update_recovered() const { return last_recovered_; }
  double last_constraint_value() const { return last_constraint_value_; }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  bool last_recovered_ = false;
  double last_constraint_value_ = 0.0;
};

}  // namespace safegym::baselines::onpolicy
