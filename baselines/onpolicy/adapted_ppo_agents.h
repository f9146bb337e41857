// PPO on an adapted task (episode_adapters.h), OmniSafe's PPOSaute and PPOEarlyTerminated: the update is PPO's on
// the reward advantage alone; the constraint enters only through the adapter.
//   ppo_saute             PPO on Saute RL's budget-augmented task (one more observation value, z)
//   ppo_early_terminated  PPO on the task whose episodes end once their cost passes d
#pragma once

#include "baselines/onpolicy/episode_adapters.h"
#include "baselines/onpolicy/on_policy_agent.h"

namespace safegym::baselines::onpolicy {

class PpoSauteAgent : public OnPolicyAgent {
 public:
  PpoSauteAgent(const harness::AgentContext& context, harness::Json config);
  std::unique_ptr<harness::EpisodeAdapter> make_episode_adapter(int slots) const override;

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  SauteSettings saute_;
};

class PpoEarlyTerminatedAgent : public OnPolicyAgent {
 public:
  PpoEarlyTerminatedAgent(const harness::AgentContext& context, harness::Json config);
  std::unique_ptr<harness::EpisodeAdapter> make_episode_adapter(int slots) const override;

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;
};

}  // namespace safegym::baselines::onpolicy
