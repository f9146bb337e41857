// Projected PPO (EPFL 2021): PPO-clip on the reward advantage, each actor step followed by the projection of the
// parameters onto the half-space of the linearised cost constraint at the epoch's start (half_space_projection.h).
// When the epoch's policy already violates the constraint (c > 0), the fallback comes first: a step along the
// negative cost gradient onto the constraint's boundary; PPO's projected steps follow from there.
//
// The fallback moves at most recovery_max_step (a parameter-space norm) per epoch, since the linearisation holds only
// near theta_k. Where the boundary is farther than that (the cap binds), the fallback stops short of it, and that
// epoch's PPO steps are projected onto the half-space through the point it reached, {g'(theta - theta_k) <= -r} with
// r = recovery_max_step |g|: the true linearised constraint shifted by c - r, the one place the projection is looser
// than the linearised constraint. Otherwise every step is projected onto the linearised constraint itself.
#pragma once

#include "baselines/onpolicy/on_policy_agent.h"

namespace safegym::baselines::onpolicy {

class PppoAgent : public OnPolicyAgent {
 public:
  PppoAgent(const harness::AgentContext& context, harness::Json config);
  // The last update: whether it began with the fallback step and whether the cap bound it; c and the cap's reach
  // r = recovery_max_step |g|; and after the update, the value of the linearised constraint g'(theta - theta_k) + c
  // and of the half-space the epoch projected onto (the same unless the cap bound).
  struct UpdateReport {
    bool recovered = false;
    bool capped = false;
    double slack = 0.0;
    double reach = 0.0;
    double constraint_value = 0.0;
    double projected_constraint_value = 0.0;
  };
  const UpdateReport& last_update() const { return last_update_; }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  UpdateReport last_update_;
};

}  // namespace safegym::baselines::onpolicy
