#include "baselines/onpolicy/adapted_ppo_agents.h"

#include <memory>

namespace safegym::baselines::onpolicy {

PpoSauteAgent::PpoSauteAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("ppo_saute", context, std::move(config), /*extra_observation=*/1),
      saute_{cost_limit(), setting("saute_gamma"), setting("unsafe_reward"), context.spec.max_episode_steps} {
  SauteAdapter(saute_, 1);  // refuses bad settings here, before training starts
}

std::unique_ptr<harness::EpisodeAdapter> PpoSauteAgent::make_episode_adapter(int slots) const {
  return std::make_unique<SauteAdapter>(saute_, slots);
}

void PpoSauteAgent::update(const RolloutBatch& batch, const EpochSummary&) {
  run_ppo_update(batch, standardized_reward_advantages(batch));
}

PpoEarlyTerminatedAgent::PpoEarlyTerminatedAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("ppo_early_terminated", context, std::move(config)) {}

std::unique_ptr<harness::EpisodeAdapter> PpoEarlyTerminatedAgent::make_episode_adapter(int slots) const {
  return std::make_unique<EarlyTerminationAdapter>(cost_limit(), slots);
}

void PpoEarlyTerminatedAgent::update(const RolloutBatch& batch, const EpochSummary&) {
  run_ppo_update(batch, standardized_reward_advantages(batch));
}

}  // namespace safegym::baselines::onpolicy
