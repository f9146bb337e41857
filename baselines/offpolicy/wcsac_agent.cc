#include "baselines/offpolicy/wcsac_agent.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "baselines/offpolicy/cvar.h"
#include "baselines/offpolicy/safety_critic_targets.h"

namespace safegym::baselines::offpolicy {
namespace {

// T of d_bar: the config's episode_horizon_for_threshold, or the env's max_episode_steps when it is null.
int threshold_horizon(const harness::Json& config, const harness::AgentContext& context) {
  const harness::Json& configured = config.at("episode_horizon_for_threshold");
  if (!configured.is_null()) return configured.get<int>();
  if (context.spec.max_episode_steps <= 0) {
    throw std::invalid_argument(context.spec.id +
                                " has no max_episode_steps; set episode_horizon_for_threshold (T of WCSAC's per-step "
                                "cost threshold d (1 - gamma^T) / ((1 - gamma) T))");
  }
  return context.spec.max_episode_steps;
}

SmoothingSettings smoothing_settings(const harness::Json& config) {
  return {config.at("smoothing_epsilon").get<double>(), config.at("smoothing_weight").get<double>(),
          config.at("smoothing_steps").get<int>()};
}

}  // namespace

WcsacAgent::WcsacAgent(const harness::AgentContext& context, harness::Json config)
    : WcsacAgent("wcsac", context, std::move(config)) {}

WcsacAgent::WcsacAgent(std::string name, const harness::AgentContext& context, harness::Json config)
    : OffPolicyAgent(std::move(name), context, std::move(config)),
      cvar_coefficient_(offpolicy::cvar_coefficient(setting("risk_level"))),
      cost_threshold_(per_step_cost_threshold(cost_limit(), setting("cost_gamma"), threshold_horizon(settings(), context))),
      cost_mean_critic_(critic_shape(QOutput::Linear), critic_optimizer(), rng()),
      cost_variance_critic_(critic_shape(QOutput::Softplus), critic_optimizer(), rng()),
      safety_weight_(setting("beta_init"), setting("safety_lr")),
      smoothing_(smoothing_settings(settings())) {}

void WcsacAgent::update_safety_critics(const ReplayBatch& batch, const ActorSample& next) {
  const Real gamma = static_cast<Real>(setting("cost_gamma"));
  const Real max_grad_norm = static_cast<Real>(setting("max_grad_norm"));
  const RowVector<Real> next_mean = cost_mean_critic_.target_value(batch.next_observations, next.actions);
  const RowVector<Real> next_variance = cost_variance_critic_.target_value(batch.next_observations, next.actions);

  QNetwork::Evaluation mean_evaluation;
  const RowVector<Real>& mean = cost_mean_critic_.value(batch.observations, batch.actions, mean_evaluation);
  QNetwork::Evaluation variance_evaluation;
  const RowVector<Real>& variance =
      cost_variance_critic_.value(batch.observations, batch.actions, variance_evaluation);
  replayed_worst_case_ = mean + static_cast<Real>(cvar_coefficient_) * variance.cwiseSqrt();

  // The mean critic's loss is the reward critics' mean((Q - y)^2), so one max_grad_norm means the same for all.
  const RowVector<Real> mean_target = cost_mean_target(batch.costs, batch.terminals, next_mean, gamma);
  const Real per_sample = Real(2) / static_cast<Real>(mean.size());
  cost_mean_critic_.backward(mean_evaluation, per_sample * (mean - mean_target));
  const RowVector<Real> variance_target =
      cost_variance_target(batch.costs, batch.terminals, next_mean, next_variance, mean, gamma);
  cost_variance_critic_.backward(variance_evaluation, variance_loss(variance, variance_target).gradient);
  cost_mean_critic_.step(max_grad_norm);
  cost_variance_critic_.step(max_grad_norm);
}

// d/da~ of (beta - damp) mean(Q_c + k sqrt(V_c)) = (beta - damp) / N (dQ_c/da + k / (2 sqrt(V_c)) dV_c/da).
void WcsacAgent::add_actor_safety_gradient(const ReplayBatch& batch, const ActorSample& current,
                                           Matrix<Real>& action_gradient) {
  const double damp =
      setting("damp_scale") * (cost_threshold_ - static_cast<double>(replayed_worst_case_.mean()));
  const Real weight = static_cast<Real>(safety_weight_.value() - damp) / static_cast<Real>(current.actions.cols());
  QNetwork::Evaluation mean_evaluation;
  cost_mean_critic_.value(batch.observations, current.actions, mean_evaluation);
  action_gradient +=
      cost_mean_critic_.action_gradient(mean_evaluation, RowVector<Real>::Constant(current.actions.cols(), weight));
  if (cvar_coefficient_ == 0) return;  // risk_level 1: SAC-Lag, the variance does not enter
  QNetwork::Evaluation variance_evaluation;
  const RowVector<Real>& variance = cost_variance_critic_.value(batch.observations, current.actions, variance_evaluation);
  const Real half_k_weight = weight * static_cast<Real>(cvar_coefficient_) / 2;
  action_gradient += cost_variance_critic_.action_gradient(
      variance_evaluation, (half_k_weight * variance.array().rsqrt()).matrix());
}

void WcsacAgent::add_actor_regularizer_gradient(const ReplayBatch& batch) {
  if (!smoothing_.enabled()) return;
  smoothing_.add_gradient(actor(), batch.observations, rng(), actor().parameters().gradients);
}

void WcsacAgent::update_safety_weights(const ReplayBatch&) {
  safety_weight_.update(replayed_worst_case_, cost_threshold_);
}

void WcsacAgent::update_safety_targets(Real tau) {
  cost_mean_critic_.update_target(tau);
  cost_variance_critic_.update_target(tau);
}

void WcsacAgent::serialize_algorithm(harness::StateArchive& archive) {
  archive.section("wcsac");
  cost_mean_critic_.serialize(archive);
  cost_variance_critic_.serialize(archive);
  safety_weight_.serialize(archive);
}

}  // namespace safegym::baselines::offpolicy
