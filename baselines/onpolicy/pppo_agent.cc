#include "baselines/onpolicy/pppo_agent.h"


#include "baselines/onpolicy/half_space_projection.h"
#include "baselines/onpolicy/surrogate.h"

namespace safegym::baselines::onpolicy {

PppoAgent::PppoAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("pppo", context, std::move(config)) {}

void PppoAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  nn::Policy<Real>& pi = policy();
  const LinearisedConstraint<Real> linearised{
      surrogate_gradient(pi, batch, centred_cost_advantages(batch)), pi.parameters().values,
      (epoch.mean_episode_cost - cost_limit()) / std::max(1.0, epoch.mean_episode_length)};
  UpdateReport& report = last_update_;
  report = UpdateReport{};
  report.slack = linearised.slack;
  // The fallback moves at most recovery_max_step per epoch: the linearised model holds only near theta_k, and a
  // small cost gradient would otherwise ask for an arbitrarily long step. Where that binds, the epoch's half-space
  // goes through the point the capped step reaches (the header says why).
  report.reach = setting("recovery_max_step") * static_cast<double>(linearised.gradient.norm());
  report.recovered = linearised.slack > 0;
  report.capped = linearised.slack > report.reach;
  LinearisedConstraint<Real> projected = linearised;
  if (report.capped) projected.slack = report.reach;
  // Infeasible at theta_k: first the fallback, a step along the negative cost gradient to the half-space's
  // boundary (the projection of theta_k itself); the PPO steps then stay on its feasible side.
  if (report.recovered) projected.project(pi.parameters().values);
  run_ppo_update(batch, standardized_reward_advantages(batch),
                 [&](nn::Policy<Real>& updated) { projected.project(updated.parameters().values); });
  report.constraint_value = linearised.value(pi.parameters().values);
  report.projected_constraint_value = projected.value(pi.parameters().values);
}

}  // namespace safegym::baselines::onpolicy
