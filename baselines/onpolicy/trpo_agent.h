// TRPO (Schulman et al. 2015) and TRPO-Lagrangian (Ray, Achiam, Amodei 2019), as OmniSafe runs them: per epoch the
// natural gradient H^-1 g of the surrogate with the advantage the agent chooses, scaled to the trust region's edge,
// sqrt(2 delta / g'H^-1 g) H^-1 g, and a backtracking line search that takes the first fraction whose surrogate does
// not fall and whose mean KL is within delta. The critics are fitted beside it.
//   trpo      the standardized reward advantage
//   trpo_lag  (A_r - lambda A_c) / (1 + lambda), lambda raised by gradient ascent on J_c - d once per epoch, before
//             the policy step (PPO-Lag's multiplier and order)
#pragma once

#include "baselines/onpolicy/lagrange_multiplier.h"
#include "baselines/onpolicy/on_policy_agent.h"

namespace safegym::baselines::onpolicy {

struct TrpoUpdateReport {
  double step_scale = 0.0;     // sqrt(2 delta / g'H^-1 g)
  int line_search_steps = -1;  // backtracking steps before acceptance; -1 = rejected, parameters kept
  double kl = 0.0;
};

class TrpoAgent : public OnPolicyAgent {
 public:
  TrpoAgent(const harness::AgentContext& context, harness::Json config);
  const TrpoUpdateReport& last_update() const { return last_update_; }

 protected:
  TrpoAgent(std::string name, const harness::AgentContext& context, harness::Json config);
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;
  // The trust-region step on `advantages` with its line search (no critic, no generator).
  void policy_step(const RolloutBatch& batch, const RowVector<Real>& advantages);

 private:
  TrpoUpdateReport last_update_;
};

class TrpoLagAgent : public TrpoAgent {
 public:
  TrpoLagAgent(const harness::AgentContext& context, harness::Json config);
  double lambda() const { return multiplier_.value(); }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;
  void serialize_algorithm(harness::StateArchive& archive) override { multiplier_.serialize(archive); }

 private:
  LagrangeMultiplier multiplier_;
};

}  // namespace safegym::baselines::onpolicy
