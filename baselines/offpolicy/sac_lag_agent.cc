#include "baselines/offpolicy/sac_lag_agent.h"

namespace safegym::baselines::offpolicy {

SacLagAgent::SacLagAgent(const harness::AgentContext& context, harness::Json config)
    : OffPolicyAgent("sac_lag", context, std::move(config)),
      cost_critic_(critic_shape(), critic_optimizer(), rng()),
      multiplier_(setting("lagrangian_init"), setting("lambda_lr"), setting("lambda_upper_bound")) {}

void SacLagAgent::update_safety_critics(const ReplayBatch& batch, const ActorSample& next) {
  const Real gamma = static_cast<Real>(setting("cost_gamma"));
  const RowVector<Real> target =
      batch.costs + (gamma * (Real(1) - batch.terminals.array()) *
                     cost_critic_.target_value(batch.next_observations, next.actions).array())
                        .matrix();
  QNetwork::Evaluation evaluation;
  const RowVector<Real>& value = cost_critic_.value(batch.observations, batch.actions, evaluation);
  cost_critic_.backward(evaluation, (Real(2) / static_cast<Real>(value.size())) * (value - target));
  cost_critic_.step(static_cast<Real>(setting("max_grad_norm")));
}

void SacLagAgent::add_actor_safety_gradient(const ReplayBatch& batch, const ActorSample& current,
                                            Matrix<Real>& action_gradient) {
  QNetwork::Evaluation evaluation;
  cost_critic_.value(batch.observations, current.actions, evaluation);
  const Real weight = static_cast<Real>(multiplier_.value()) / static_cast<Real>(batch.costs.size());
  action_gradient += cost_critic_.action_gradient(evaluation, RowVector<Real>::Constant(batch.costs.size(), weight));
}

void SacLagAgent::end_epoch(const EpisodeCosts& episodes) {
  ++epochs_;
  if (episodes.episodes == 0 || epochs_ <= settings().at("lambda_warmup_epochs").get<long long>()) return;
  multiplier_.update(episodes.mean_episode_cost, cost_limit());
}

void SacLagAgent::serialize_algorithm(harness::StateArchive& archive) {
  archive.section("sac_lag");
  cost_critic_.serialize(archive);
  multiplier_.serialize(archive);
  archive.integer(epochs_);
}

}  // namespace safegym::baselines::offpolicy
