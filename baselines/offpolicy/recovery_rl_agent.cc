#include "baselines/offpolicy/recovery_rl_agent.h"

#include <stdexcept>

namespace safegym::baselines::offpolicy {
namespace {

constexpr std::uint64_t kRiskSeedSalt = 0x9FB21C651E98DF25ULL;

}  // namespace

RecoveryRlAgent::RecoveryRlAgent(const harness::AgentContext& context, harness::Json config)
    : OffPolicyAgent("recovery_rl", context, std::move(config)),
      risk_critic_1_(critic_shape(), nn::AdamSettings{.learning_rate = setting("risk_lr")}, rng()),
      risk_critic_2_(critic_shape(), nn::AdamSettings{.learning_rate = setting("risk_lr")}, rng()),
      recovery_actor_(replay().observation_size(), actor().action_size(),
                      settings().at("hidden_sizes").get<std::vector<int>>(),
                      nn::parse_activation(settings().at("activation").get<std::string>()), rng()),
      recovery_optimizer_(recovery_actor_.parameters().size(),
                          nn::AdamSettings{.learning_rate = setting("recovery_lr")}),
      recovery_replay_(replay().capacity(), replay().observation_size(), actor().action_size()),
      risk_rng_(context.seed ^ kRiskSeedSalt) {
  const double threshold = setting("risk_threshold");
  const double gamma = setting("risk_gamma");
  if (!(threshold >= 0.0 && threshold <= 1.0)) {
    throw std::invalid_argument("recovery_rl: risk_threshold is a probability in [0, 1], got " +
                                std::to_string(threshold));
  }
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    throw std::invalid_argument("recovery_rl: risk_gamma must be in [0, 1), got " + std::to_string(gamma));
  }
}

RowVector<Real> RecoveryRlAgent::risk(const Matrix<Real>& observations, const Matrix<Real>& actions) const {
  QNetwork::Evaluation first;
  QNetwork::Evaluation second;
  return risk_critic_1_.value(observations, actions, first)
      .cwiseMax(risk_critic_2_.value(observations, actions, second));
}

int RecoveryRlAgent::shield(const Matrix<Real>& observations, Matrix<Real>& actions, Rng* rng) {
  const RowVector<Real> q = risk(observations, actions);
  const Real threshold = static_cast<Real>(setting("risk_threshold"));
  if (!(q.array() > threshold).any()) return 0;
  ActorSample recovery;
  recovery_actor_.sample(observations, rng, recovery);
  int replaced = 0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (q[i] > threshold) {
      actions.col(i) = recovery.actions.col(i);
      ++replaced;
    }
  }
  return replaced;
}

void RecoveryRlAgent::risk_step() {
  recovery_replay_.sample(settings().at("batch_size").get<int>(), risk_rng_, risk_batch_);
  const ReplayBatch& batch = risk_batch_;
  const Real n = static_cast<Real>(batch.costs.size());
  const Real gamma = static_cast<Real>(setting("risk_gamma"));
  const Real max_grad_norm = static_cast<Real>(setting("max_grad_norm"));

  // The composite policy's next action: the task policy's sample, or the recovery policy's where the shield acts.
  ActorSample task_next;
  actor().sample(batch.next_observations, &risk_rng_, task_next);
  Matrix<Real> next_actions = task_next.actions;
  shield(batch.next_observations, next_actions, &risk_rng_);
  const RowVector<Real> next_risk = risk_critic_1_.target_value(batch.next_observations, next_actions)
                                        .cwiseMax(risk_critic_2_.target_value(batch.next_observations, next_actions));
  const RowVector<Real> violation = (batch.costs.array() > Real(0)).cast<Real>();
  const RowVector<Real> target =
      (violation.array() + (Real(1) - violation.array()) * gamma * (Real(1) - batch.terminals.array()) *
                               next_risk.array())
          .matrix();
  for (QNetwork* critic : {&risk_critic_1_, &risk_critic_2_}) {
    QNetwork::Evaluation evaluation;
    const RowVector<Real>& value = critic->value(batch.observations, batch.actions, evaluation);
    critic->backward(evaluation, (Real(2) / n) * (value - target));
    critic->step(max_grad_norm);
  }

  // The recovery policy: minimise max(Q1, Q2)(s, a), a ~ pi_rec(.|s) by reparameterisation.
  ActorSample recovery;
  recovery_actor_.sample(batch.observations, &risk_rng_, recovery);
  QNetwork::Evaluation first;
  QNetwork::Evaluation second;
  const RowVector<Real>& q1 = risk_critic_1_.value(batch.observations, recovery.actions, first);
  const RowVector<Real>& q2 = risk_critic_2_.value(batch.observations, recovery.actions, second);
  const RowVector<Real> first_weight = (q1.array() >= q2.array()).cast<Real>() / n;
  const RowVector<Real> second_weight = (q1.array() < q2.array()).cast<Real>() / n;
  const Matrix<Real> action_gradient =
      risk_critic_1_.action_gradient(first, first_weight) + risk_critic_2_.action_gradient(second, second_weight);
  recovery_actor_.parameters().zero_gradients();
  recovery_actor_.backward(recovery, action_gradient, RowVector<Real>::Zero(recovery.actions.cols()));
  nn::clip_gradient_norm(recovery_actor_.parameters(), max_grad_norm);
  recovery_optimizer_.step(recovery_actor_.parameters());
}

void RecoveryRlAgent::update_safety_critics(const ReplayBatch&, const ActorSample&) { risk_step(); }

void RecoveryRlAgent::update_safety_targets(Real) {
  const Real tau = static_cast<Real>(setting("risk_tau"));
  risk_critic_1_.update_target(tau);
  risk_critic_2_.update_target(tau);
}

void RecoveryRlAgent::warmup_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  OffPolicyAgent::warmup_actions(observations, actions);
  proposed_ = actions;
}

void RecoveryRlAgent::training_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  if (!pretrained_) {
    // The warm-up's uniform random steps are the offline data Q_risk and pi_rec learn from before the shield acts.
    const long long updates = settings().at("risk_pretrain_updates").get<long long>();
    for (long long k = 0; k < updates && recovery_replay_.size() > 0; ++k) {
      risk_step();
      update_safety_targets(0);
    }
    pretrained_ = true;
  }
  OffPolicyAgent::training_actions(observations, actions);
  proposed_ = actions;
  interventions_ += shield(observations, actions, &rng());
  shielded_steps_ += actions.cols();
}

void RecoveryRlAgent::evaluation_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  OffPolicyAgent::evaluation_actions(observations, actions);
  shield(observations, actions, nullptr);
}

void RecoveryRlAgent::observed_step(const Eigen::Ref<const Vector<Real>>& observation,
                                    const Eigen::Ref<const Vector<Real>>& executed, const StoredTransition& stored,
                                    const Vector<Real>& next_observation) {
  recovery_replay_.store(observation, executed, stored.reward, stored.cost, next_observation, stored.terminal);
}

void RecoveryRlAgent::serialize_algorithm(harness::StateArchive& archive) {
  archive.section("recovery_rl");
  risk_critic_1_.serialize(archive);
  risk_critic_2_.serialize(archive);
  nn::serialize_values(archive, recovery_actor_.parameters().values, "recovery actor parameters");
  recovery_optimizer_.serialize(archive);
  recovery_replay_.serialize(archive);
  archive.rng(risk_rng_);
  archive.boolean(pretrained_);
  archive.integer(interventions_);
  archive.integer(shielded_steps_);
}

}  // namespace safegym::baselines::offpolicy
