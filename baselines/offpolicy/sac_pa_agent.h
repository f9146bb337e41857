// SAC with penalty autotune (SAC-PA, spec/baselines.md §8): SAC on reward_scale * r - p * c, where c is the step's
// cost (on the hard-constraint tasks, the failure indicator) and p is tuned by PenaltyAutotune. The same class is
// the learned safety supervisor LSS, which is SAC-PA with reward_scale 0 (the env's task=none): its soft critics
// then value only staying alive (the entropy bonus) against the penalty, and Q_V = {(s, a): min(Q1, Q2) > 0} is its
// estimate of the viable set.
#pragma once

#include <string>

#include "baselines/offpolicy/off_policy_agent.h"
#include "baselines/offpolicy/penalty_autotune.h"
#include "harness/viability_estimate.h"

namespace safegym::baselines::offpolicy {

class SacPaAgent : public OffPolicyAgent, public harness::ViabilityEstimate {
 public:
  // `name` is "sac_pa" or "lss" (the registry's names of the two configs).
  SacPaAgent(std::string name, const harness::AgentContext& context, harness::Json config);

  double penalty() const { return penalty_.value(); }
  // min(Q1, Q2)(s, a) of this agent's own critics.
  double safety_value(std::span<const double> obs, std::span<const double> action) override;

 protected:
  RowVector<Real> critic_reward(const ReplayBatch& batch) const override;
  void update_safety_weights(const ReplayBatch& batch) override { penalty_.update(batch.costs); }
  void serialize_algorithm(harness::StateArchive& archive) override;
  // min(Q1, Q2) of `critics` for each column of (observations, actions).
  static RowVector<Real> viability_values(QNetwork& first, QNetwork& second, const Matrix<Real>& observations,
                                          const Matrix<Real>& actions);
  Matrix<Real> observation_matrix(std::span<const double> obs) const;

  PenaltyAutotune& penalty_autotune() { return penalty_; }

 private:
  PenaltyAutotune penalty_;
};

// The registry's two names for the class.
class SacPenaltyAutotuneAgent final : public SacPaAgent {
 public:
  SacPenaltyAutotuneAgent(const harness::AgentContext& context, harness::Json config)
      : SacPaAgent("sac_pa", context, std::move(config)) {}
};

class LearnedSafetySupervisorAgent final : public SacPaAgent {
 public:
  LearnedSafetySupervisorAgent(const harness::AgentContext& context, harness::Json config)
      : SacPaAgent("lss", context, std::move(config)) {}
};

}  // namespace safegym::baselines::offpolicy
