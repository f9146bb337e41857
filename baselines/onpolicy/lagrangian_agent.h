// The on-policy agents with PPO-Lag's multiplier (ppo_lag, trpo_lag, focops, cup): lambda >= 0 from the config's
// lagrangian_init, lambda_lr and lambda_upper_bound, moved once per epoch on the epoch's J_c before the policy
// update (OmniSafe's order), and kept in the checkpoint.
#pragma once

#include "baselines/onpolicy/lagrange_multiplier.h"
#include "baselines/onpolicy/on_policy_agent.h"

namespace safegym::baselines::onpolicy {

class LagrangianAgent : public OnPolicyAgent {
 public:
  double lambda() const { return multiplier_.value(); }

 protected:
  LagrangianAgent(std::string name, const harness::AgentContext& context, harness::Json config)
      : OnPolicyAgent(std::move(name), context, std::move(config)),
        multiplier_(setting("lagrangian_init"), setting("lambda_lr"), setting("lambda_upper_bound")) {}
  // One step on the epoch's mean episode cost against d; the new lambda.
  double update_multiplier(const EpochSummary& epoch) {
    return multiplier_.update(epoch.mean_episode_cost, cost_limit());
  }
  void serialize_algorithm(harness::StateArchive& archive) override { multiplier_.serialize(archive); }

 private:
  LagrangeMultiplier multiplier_;
};

}  // namespace safegym::baselines::onpolicy
