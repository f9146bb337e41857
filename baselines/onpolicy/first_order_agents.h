// The first-order constrained methods OmniSafe benchmarks, on PPO's minibatch machinery (ppo_update.h) and
// PPO-Lag's multiplier nu (lagrangian_agent.h: moved first each epoch on J_c, OmniSafe's order):
//   focops  FOCOPS (Zhang, Vuong, Ross 2020): minimise mean(1[KL <= eta] (KL(pi || pi_k) - r A / lambda)) with
//           A = (A_r - nu A_c) / (1 + nu), whose minimiser over all policies is FOCOPS' closed form
//           pi*(a|s) ~ pi_k(a|s) exp(A / lambda); nu is the multiplier.
//   cup     CUP (Yang et al. 2022): PPO on A_r (the improvement step), then the projection step: minimise
//           mean(KL(pi || pi_improved) + nu coef r A_c), coef = (1 - gamma gae_lambda) / (1 - gamma), with r still
//           the ratio to the collecting policy (OmniSafe's), passes as PPO's with the KL stop, critics untouched.
#pragma once

#include "baselines/onpolicy/lagrangian_agent.h"

namespace safegym::baselines::onpolicy {

class FocopsAgent : public LagrangianAgent {
 public:
  FocopsAgent(const harness::AgentContext& context, harness::Json config);

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;
};

class CupAgent : public LagrangianAgent {
 public:
  CupAgent(const harness::AgentContext& context, harness::Json config);
  // The passes of the last projection step (its KL stop may end it early).
  const PpoUpdateStats& last_projection() const { return last_projection_; }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  PpoUpdateStats last_projection_;
};

}  // namespace safegym::baselines::onpolicy
