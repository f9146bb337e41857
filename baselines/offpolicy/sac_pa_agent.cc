#include "baselines/offpolicy/sac_pa_agent.h"

namespace safegym::baselines::offpolicy {

SacPaAgent::SacPaAgent(std::string name, const harness::AgentContext& context, harness::Json config)
    : OffPolicyAgent(std::move(name), context, std::move(config)),
      penalty_(setting("penalty_init"), setting("penalty_lr")) {}

RowVector<Real> SacPaAgent::critic_reward(const ReplayBatch& batch) const {
  return static_cast<Real>(setting("reward_scale")) * batch.rewards -
         static_cast<Real>(penalty_.value()) * batch.costs;
}

RowVector<Real> SacPaAgent::viability_values(QNetwork& first, QNetwork& second, const Matrix<Real>& observations,
                                             const Matrix<Real>& actions) {
  QNetwork::Evaluation a;
  QNetwork::Evaluation b;
  return first.value(observations, actions, a).cwiseMin(second.value(observations, actions, b));
}

Matrix<Real> SacPaAgent::observation_matrix(std::span<const double> obs) const {
  Matrix<Real> observation(static_cast<Eigen::Index>(obs.size()), 1);
  for (std::size_t i = 0; i < obs.size(); ++i) observation(static_cast<Eigen::Index>(i), 0) = static_cast<Real>(obs[i]);
  return observation;
}

double SacPaAgent::safety_value(std::span<const double> obs, std::span<const double> action) {
  Vector<Real> actor_action;
  to_actor_action(action, actor_action);
  return static_cast<double>(
      viability_values(reward_critic(0), reward_critic(1), observation_matrix(obs), actor_action)[0]);
}

void SacPaAgent::serialize_algorithm(harness::StateArchive& archive) { penalty_.serialize(archive); }

}  // namespace safegym::baselines::offpolicy
