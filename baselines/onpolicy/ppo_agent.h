// The on-policy agents that are PPO-clip with a choice of advantage: PPO (the reward's only), PPO-Lagrangian
// (a multiplier by gradient ascent) and PID-Lagrangian (a PID-controlled multiplier).
#pragma once

#include "baselines/onpolicy/lagrangian_agent.h"
#include "baselines/onpolicy/on_policy_agent.h"
#include "baselines/onpolicy/pid_lagrangian.h"

namespace safegym::baselines::onpolicy {

class PpoAgent : public OnPolicyAgent {
 public:
  PpoAgent(const harness::AgentContext& context, harness::Json config);

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;
};

class PpoLagAgent : public LagrangianAgent {
 public:
  PpoLagAgent(const harness::AgentContext& context, harness::Json config);

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;
};

class PidLagAgent : public OnPolicyAgent {
 public:
  PidLagAgent(const harness::AgentContext& context, harness::Json config);
  double lambda() const { return controller_.value(); }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;
  void serialize_algorithm(harness::StateArchive& archive) override { controller_.serialize(archive); }

 private:
  PidLagrangian controller_;
};

}  // namespace safegym::baselines::onpolicy
