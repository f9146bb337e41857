// SAC-Lagrangian in OmniSafe's episodic form (spec/baselines.md §3.4, §4.1): a cost critic Q_c learns the
// discounted cost, the actor minimises (alpha log pi - min Q + lambda Q_c) / (1 + lambda), and lambda >= 0 takes an
// Adam step on -lambda (J_c - d) at the end of every epoch from the mean cost of the episodes that finished in it.
#pragma once

#include "baselines/offpolicy/off_policy_agent.h"
#include "baselines/onpolicy/lagrange_multiplier.h"

namespace safegym::baselines::offpolicy {

class SacLagAgent final : public OffPolicyAgent {
 public:
  SacLagAgent(const harness::AgentContext& context, harness::Json config);

  double lambda() const { return multiplier_.value(); }
  QNetwork& cost_critic() { return cost_critic_; }

 protected:
  void update_safety_critics(const ReplayBatch& batch, const ActorSample& next) override;
  void add_actor_safety_gradient(const ReplayBatch& batch, const ActorSample& current,
                                 Matrix<Real>& action_gradient) override;
  Real actor_loss_scale() const override { return Real(1) + static_cast<Real>(multiplier_.value()); }
  void update_safety_targets(Real tau) override { cost_critic_.update_target(tau); }
  void end_epoch(const EpisodeCosts& episodes) override;
  void serialize_algorithm(harness::StateArchive& archive) override;

 private:
  QNetwork cost_critic_;
  onpolicy::LagrangeMultiplier multiplier_;
  long long epochs_ = 0;
};

}  // namespace safegym::baselines::offpolicy
