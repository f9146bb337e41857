#include "baselines/onpolicy/pppo_agent.h"

#include <algorithm>

#include "baselines/onpolicy/half_space_projection.h"
#include "baselines/onpolicy/surrogate.h"

namespace safegym::baselines::onpolicy {

PppoAgent::PppoAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("pppo", context, std::move(config)) {}

void PppoAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  nn::Policy<Real>& pi = policy();
  LinearisedConstraint<Real> constraint{
      surrogate_gradient(pi, batch, centred_cost_advantages(batch)), pi.parameters().values,
      (epoch.mean_episode_cost - cost_limit()) / std::max(1.0, epoch.mean_episode_length)};
  // The fallback moves at most recovery_max_step per epoch: the linearised model holds only near theta_k, and a
  // small cost gradient would otherwise ask for an arbitrarily long step.
  const double reachable = setting("recovery_max_step") * static_cast<double>(constraint.gradient.norm());
  last_recovered_ = constraint.slack > 0;
  constraint.slack = std::min(constraint.slack, reachable);
  // Infeasible at theta_k: first the fallback, a step along the negative cost gradient to the constraint's
  // boundary (the projection of theta_k itself); the PPO steps then stay on the feasible side.
  if (last_recovered_) constraint.project(pi.parameters().values);
  run_ppo_update(batch, standardized_reward_advantages(batch),
                 [&](nn::Policy<Real>& updated) { constraint.project(updated.parameters().values); });
  last_constraint_value_ = constraint.value(pi.parameters().values);
}

}  // namespace safegym::baselines::onpolicy
