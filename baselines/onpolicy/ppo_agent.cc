#include "baselines/onpolicy/ppo_agent.h"

namespace safegym::baselines::onpolicy {

PpoAgent::PpoAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("ppo", context, std::move(config)) {}

void PpoAgent::update(const RolloutBatch& batch, const EpochSummary&) {
  run_ppo_update(batch, standardized_reward_advantages(batch));
}

PpoLagAgent::PpoLagAgent(const harness::AgentContext& context, harness::Json config)
    : LagrangianAgent("ppo_lag", context, std::move(config)) {}

void PpoLagAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  // The multiplier moves first, on this epoch's cost, then the policy follows the new penalty (OmniSafe's order).
  const double lambda = update_multiplier(epoch);
  run_ppo_update(batch, penalized_advantages(batch, lambda, /*normalize=*/true));
}

PidLagAgent::PidLagAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("pid_lag", context, std::move(config)),
      controller_({.kp = setting("pid_kp"),
                   .ki = setting("pid_ki"),
                   .kd = setting("pid_kd"),
                   .d_delay = settings().at("pid_d_delay").get<int>(),
                   .delta_p_ema_alpha = setting("pid_delta_p_ema_alpha"),
                   .delta_d_ema_alpha = setting("pid_delta_d_ema_alpha"),
                   .penalty_max = setting("pid_penalty_max"),
                   .initial = setting("lagrangian_init")}) {}

void PidLagAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  const double lambda = controller_.update(epoch.mean_episode_cost, cost_limit());
  run_ppo_update(batch, penalized_advantages(batch, lambda, settings().at("pid_sum_norm").get<bool>()));
}

}  // namespace safegym::baselines::onpolicy
