#include "baselines/onpolicy/first_order_agents.h"

namespace safegym::baselines::onpolicy {

FocopsAgent::FocopsAgent(const harness::AgentContext& context, harness::Json config)
    : LagrangianAgent("focops", context, std::move(config)) {}

void FocopsAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  const double nu = update_multiplier(epoch);
  const RowVector<Real> advantages =
      penalized_advantages(batch, nu, /*normalize=*/true) / static_cast<Real>(setting("focops_lambda"));
  PpoSettings settings = ppo_settings();
  settings.objective = PolicyObjective::KlRegularised;
  settings.kl_threshold = setting("focops_eta");
  run_policy_update(batch, advantages, settings);
}

CupAgent::CupAgent(const harness::AgentContext& context, harness::Json config)
    : LagrangianAgent("cup", context, std::move(config)) {}

void CupAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  const double nu = update_multiplier(epoch);
  run_ppo_update(batch, standardized_reward_advantages(batch));
  const double coefficient = (1.0 - setting("gamma") * setting("gae_lambda")) / (1.0 - setting("gamma"));
  // The loss mean(KL - r A) with A = -nu coef A_c is mean(KL + nu coef r A_c).
  const RowVector<Real> advantages = static_cast<Real>(-nu * coefficient) * centred_cost_advantages(batch);
  PpoSettings settings = ppo_settings();
  settings.objective = PolicyObjective::KlRegularised;
  settings.train_critics = false;
  last_projection_ = run_policy_update(batch, advantages, settings);
}

}  // namespace safegym::baselines::onpolicy
