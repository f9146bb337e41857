// Worst-Case SAC (Yang, Simao, Tindemans, Spaan, AAAI 2021; spec/baselines.md §7.2) and WCSAC+ (§7.4). SAC plus a
// Gaussian model of the discounted cost return: a mean critic Q_c and a variance critic V_c give the CVaR bound
// Gamma = Q_c + k(alpha) sqrt(V_c); the actor pays (beta - damp) Gamma(s, a~), beta = softplus(theta) is pushed up
// while Gamma(s, a_buf) exceeds the per-step threshold d_bar and down below it, and damp = damp_scale * mean(d_bar -
// Gamma(s, a_buf)) is the MDMM damping of the original. WCSAC+ is the same agent with an AdamW actor and the SR2L
// smoothing regulariser switched on by its config (wcsac_plus.yaml); it only has its own name.
#pragma once

#include "baselines/offpolicy/off_policy_agent.h"
#include "baselines/offpolicy/safety_weight.h"
#include "baselines/offpolicy/smoothing_regularizer.h"

namespace safegym::baselines::offpolicy {

class WcsacAgent : public OffPolicyAgent {
 public:
  WcsacAgent(const harness::AgentContext& context, harness::Json config);

  double safety_weight() const { return safety_weight_.value(); }
  double cost_threshold() const { return cost_threshold_; }  // d_bar
  double cvar_coefficient() const { return cvar_coefficient_; }  // k(alpha)
  // Gamma(s, a) = Q_c + k sqrt(V_c) on the last gradient step's replayed pairs (what MDMM's damping reads).
  const RowVector<Real>& replayed_worst_case() const { return replayed_worst_case_; }
  QNetwork& cost_mean_critic() { return cost_mean_critic_; }
  QNetwork& cost_variance_critic() { return cost_variance_critic_; }

 protected:
  WcsacAgent(std::string name, const harness::AgentContext& context, harness::Json config);

  void update_safety_critics(const ReplayBatch& batch, const ActorSample& next) override;
  void add_actor_safety_gradient(const ReplayBatch& batch, const ActorSample& current,
                                 Matrix<Real>& action_gradient) override;
  void add_actor_regularizer_gradient(const ReplayBatch& batch) override;
  void update_safety_weights(const ReplayBatch& batch) override;
  void update_safety_targets(Real tau) override;
  void serialize_algorithm(harness::StateArchive& archive) override;

 private:
  double cvar_coefficient_;
  double cost_threshold_;
  QNetwork cost_mean_critic_;
  QNetwork cost_variance_critic_;
  SafetyWeight safety_weight_;
  SmoothingRegularizer smoothing_;
  // Gamma(s, a_buf) of the current batch, from the critics as update_safety_critics() found them: the damping and
  // beta's loss of the same gradient step read it, as the original's single graph does.
  RowVector<Real> replayed_worst_case_;
};

class WcsacPlusAgent final : public WcsacAgent {
 public:
  WcsacPlusAgent(const harness::AgentContext& context, harness::Json config)
      : WcsacAgent("wcsac_plus", context, std::move(config)) {}
};

}  // namespace safegym::baselines::offpolicy
