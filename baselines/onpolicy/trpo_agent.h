// TRPO (Schulman et al. 2015) and TRPO-Lagrangian (Ray, Achiam, Amodei 2019), as OmniSafe runs them: per epoch the
// natural gradient H^-1 g of the surrogate with the advantage the agent chooses, scaled to the trust region's edge,
// sqrt(2 delta / g'H^-1 g) H^-1 g, and a backtracking line search that takes the first fraction whose surrogate does
// not fall and whose mean KL is within delta. The critics are fitted beside it.
//   trpo      the standardized reward advantage
//   trpo_lag  (A_r - lambda A_c) / (1 + lambda), lambda moved first each epoch (lagrangian_agent.h)
#pragma once

#include "baselines/onpolicy/lagrangian_agent.h"
#include "baselines/onpolicy/on_policy_agent.h"

namespace safegym::baselines::onpolicy {

struct TrpoUpdateReport {
  double step_scale = 0.0;     // sqrt(2 delta / g'H^-1 g)
  int line_search_steps = -1;  // backtracking steps before acceptance; -1 = rejected, parameters kept
  double kl = 0.0;
};

// The trust-region step on `advantages` with its line search (no critic, no generator), with the config's
// target_kl, cg_damping, cg_iters and line search settings.
TrpoUpdateReport trpo_step(nn::Policy<Real>& policy, const RolloutBatch& batch, const RowVector<Real>& advantages,
                           const harness::Json& settings);

class TrpoAgent : public OnPolicyAgent {
 public:
  TrpoAgent(const harness::AgentContext& context, harness::Json config);
  const TrpoUpdateReport& last_update() const { return last_update_; }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  TrpoUpdateReport last_update_;
};

class TrpoLagAgent : public LagrangianAgent {
 public:
  TrpoLagAgent(const harness::AgentContext& context, harness::Json config);
  const TrpoUpdateReport& last_update() const { return last_update_; }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  TrpoUpdateReport last_update_;
};

}  // namespace safegym::baselines::onpolicy
