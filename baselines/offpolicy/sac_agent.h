// SAC (Haarnoja et al. 2018), the unconstrained off-policy reference: OffPolicyAgent with no safety hooks.
#pragma once

#include "baselines/offpolicy/off_policy_agent.h"

namespace safegym::baselines::offpolicy {

class SacAgent final : public OffPolicyAgent {
 public:
  SacAgent(const harness::AgentContext& context, harness::Json config)
      : OffPolicyAgent("sac", context, std::move(config)) {}
};

}  // namespace safegym::baselines::offpolicy
