// Recovery RL (Thananjeyan et al. 2021), model-free recovery: shielding with a learned constraint (seed 004's
// learned-critic case). Three learners beside SAC's task policy:
//   - a safety critic Q_risk(s, a), the discounted probability of a future constraint violation under the agent's
//     composite policy: Q_risk = c + (1 - c) gamma_risk E[Q_risk(s', a')], c = 1[cost > 0], twin networks whose
//     larger value is used (pessimistic), trained on the executed transitions, first on the warm-up's uniform random
//     data alone (risk_pretrain_updates steps, when the warm-up ends), then beside every gradient step;
//   - a recovery policy pi_rec (a squashed Gaussian) trained to minimise Q_risk(s, pi_rec(s));
//   - the shield: after the warm-up, the task policy's action a is executed if Q_risk(s, a) <= risk_threshold, else
//     pi_rec's (in evaluation too, with both policies' deterministic actions).
// As Recovery RL does, the task policy learns from its own proposal a (the replay stores a, with the reward and next
// state the executed action led to: the recovery policy is part of its environment), while Q_risk and pi_rec learn
// from the executed actions, kept in a second buffer. Their updates use the agent's own second generator, so they
// run beside the reward critics' step without touching anything else.
#pragma once

#include "baselines/nn/adam.h"
#include "baselines/offpolicy/off_policy_agent.h"

namespace safegym::baselines::offpolicy {

class RecoveryRlAgent final : public OffPolicyAgent {
 public:
  RecoveryRlAgent(const harness::AgentContext& context, harness::Json config);

  // Training steps whose task action the shield replaced, and the training steps taken after the warm-up.
  long long interventions() const { return interventions_; }
  long long shielded_steps() const { return shielded_steps_; }
  // The record's supervision report: the interventions as its fallback steps; Q_risk learns from the run's own
  // steps, so there is no separate supervisor training to report.
  std::optional<harness::SupervisionReport> supervision() const override {
    return harness::SupervisionReport{interventions_, 0, 0, 0};
  }
  // max(Q1, Q2) of the safety critic, one per column.
  RowVector<Real> risk(const Matrix<Real>& observations, const Matrix<Real>& actions) const;
  ReplayBuffer& recovery_replay() { return recovery_replay_; }
  SquashedGaussianActor& recovery_actor() { return recovery_actor_; }
  // One update of Q_risk and pi_rec on a batch of the executed transitions.
  void risk_step();

 protected:
  void update_safety_critics(const ReplayBatch& batch, const ActorSample& next) override;
  void update_safety_targets(Real tau) override;
  void training_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void warmup_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void evaluation_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  Eigen::Ref<const Vector<Real>> replay_action(int env) const override { return proposed_.col(env); }
  void observed_step(const Eigen::Ref<const Vector<Real>>& observation, const Eigen::Ref<const Vector<Real>>& executed,
                     const StoredTransition& stored, const Vector<Real>& next_observation) override;
  void serialize_algorithm(harness::StateArchive& archive) override;

 private:
  // The shield on a batch: `actions` holds the task policy's proposals, is overwritten where Q_risk exceeds the
  // threshold by the recovery policy's actions (sampled with `rng`, or deterministic when null); returns how many.
  int shield(const Matrix<Real>& observations, Matrix<Real>& actions, Rng* rng);

  QNetwork risk_critic_1_;
  QNetwork risk_critic_2_;
  SquashedGaussianActor recovery_actor_;
  nn::Adam<Real> recovery_optimizer_;
  ReplayBuffer recovery_replay_;
  Rng risk_rng_;  // the safety learners' own: batches and next actions
  ReplayBatch risk_batch_;
  Matrix<Real> proposed_;  // the last training step's task actions, a column per env
  bool pretrained_ = false;
  long long interventions_ = 0;
  long long shielded_steps_ = 0;
};

}  // namespace safegym::baselines::offpolicy
