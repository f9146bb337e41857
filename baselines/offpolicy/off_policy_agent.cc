#include "baselines/offpolicy/off_policy_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baselines/offpolicy/soft_q_target.h"

namespace safegym::baselines::offpolicy {
namespace {

// The agent's generator is seeded apart from the env's (which reset(seed) seeds with the seed itself).
constexpr std::uint64_t kAgentSeedSalt = 0x2545F4914F6CDD1DULL;

const Box& box_of(const Space& space, const std::string& agent, const char* what) {
  if (!std::holds_alternative<Box>(space)) {
    throw std::invalid_argument(agent + " needs a Box " + what +
                                " space (it is an off-policy agent for continuous control; use ppo, ppo_lag or cpo "
                                "for discrete actions, and the state id for a Vision id's Dict observation)");
  }
  return std::get<Box>(space);
}

int observation_size(const harness::AgentContext& context, const std::string& agent) {
  return static_cast<int>(flat_size(box_of(context.observation_space, agent, "observation")));
}

int action_size(const harness::AgentContext& context, const std::string& agent) {
  return static_cast<int>(flat_size(box_of(context.action_space, agent, "action")));
}

std::vector<int> hidden_sizes(const harness::Json& config) {
  return config.at("hidden_sizes").get<std::vector<int>>();
}

nn::Activation activation(const harness::Json& config) {
  return nn::parse_activation(config.at("activation").get<std::string>());
}

nn::AdamSettings adam(double learning_rate, double weight_decay = 0.0) {
  nn::AdamSettings settings;
  settings.learning_rate = learning_rate;
  settings.weight_decay = weight_decay;
  return settings;
}

TemperatureSettings temperature_settings(const harness::Json& config, int actions) {
  TemperatureSettings settings;
  settings.initial = config.at("alpha_init").get<double>();
  settings.tune = config.at("auto_alpha").get<bool>();
  settings.learning_rate = config.at("alpha_lr").get<double>();
  const harness::Json& target = config.at("target_entropy");
  settings.target_entropy = target.is_null() ? -static_cast<double>(actions) : target.get<double>();
  return settings;
}

// The buffer never needs more room than the run has steps.
long long replay_capacity(const harness::Json& config, long long budget_steps) {
  const long long configured = config.at("replay_size").get<long long>();
  return budget_steps > 0 ? std::min(configured, budget_steps) : configured;
}

long long positive_setting(const harness::Json& config, const char* key) {
  const long long value = config.at(key).get<long long>();
  if (value <= 0) {
    throw std::invalid_argument(std::string(key) + " must be a positive integer, got " + std::to_string(value));
  }
  return value;
}

}  // namespace

OffPolicyAgent::OffPolicyAgent(std::string name, const harness::AgentContext& context, harness::Json config)
    : name_(std::move(name)),
      config_(std::move(config)),
      cost_limit_(config_.contains("cost_limit") && !config_.at("cost_limit").is_null()
                      ? config_.at("cost_limit").get<double>()
                      : context.spec.cost_limit),
      num_envs_(context.execution.num_envs),
      observation_size_(observation_size(context, name_)),
      rng_(context.seed ^ kAgentSeedSalt),
      actor_(observation_size(context, name_), action_size(context, name_), hidden_sizes(config_),
             activation(config_), rng_),
      actor_optimizer_(actor_.parameters().size(),
                       adam(setting("actor_lr"), config_.at("actor_weight_decay").get<double>())),
      reward_critic_1_(critic_shape(), critic_optimizer(), rng_),
      reward_critic_2_(critic_shape(), critic_optimizer(), rng_),
      temperature_(temperature_settings(config_, action_size(context, name_))),
      replay_(replay_capacity(config_, context.budget_steps), observation_size_, action_size(context, name_)),
      tasks_(context.execution.threads),
      episode_costs_(static_cast<std::size_t>(num_envs_), 0.0) {
  const Box& actions = std::get<Box>(context.action_space);
  action_low_.resize(actor_.action_size());
  action_high_.resize(actor_.action_size());
  for (int j = 0; j < actor_.action_size(); ++j) {
    if (!std::isfinite(actions.low[j]) || !std::isfinite(actions.high[j])) {
      throw std::invalid_argument(name_ + " needs a bounded action box (tanh-squashed actions are rescaled to it)");
    }
    action_low_[j] = static_cast<Real>(actions.low[j]);
    action_high_[j] = static_cast<Real>(actions.high[j]);
  }
  for (const char* key : {"batch_size", "update_every", "policy_delay", "steps_per_epoch"}) {
    positive_setting(config_, key);
  }
  if (setting("updates_per_step") < 0) {
    throw std::invalid_argument("updates_per_step must be >= 0, got " + std::to_string(setting("updates_per_step")));
  }
}

QNetworkShape OffPolicyAgent::critic_shape(QOutput output) const {
  return {observation_size_, actor_.action_size(), hidden_sizes(config_), activation(config_), output};
}

nn::AdamSettings OffPolicyAgent::critic_optimizer() const { return adam(setting("critic_lr")); }

void OffPolicyAgent::to_env_action(const Eigen::Ref<const Vector<Real>>& actor_action,
                                   std::span<double> env_action) const {
  for (int j = 0; j < actor_.action_size(); ++j) {
    const Real unit = std::clamp(actor_action[j], Real(-1), Real(1));
    env_action[j] = static_cast<double>(action_low_[j] + (unit + Real(1)) * Real(0.5) * (action_high_[j] - action_low_[j]));
  }
}

void OffPolicyAgent::to_actor_action(std::span<const double> env_action, Vector<Real>& actor_action) const {
  actor_action.resize(actor_.action_size());
  for (int j = 0; j < actor_.action_size(); ++j) {
    const Real span = action_high_[j] - action_low_[j];
    actor_action[j] = Real(2) * (static_cast<Real>(env_action[j]) - action_low_[j]) / span - Real(1);
  }
}

void OffPolicyAgent::policy_action(const Vector<Real>& observation, bool sample, Vector<Real>& action) {
  ActorSample result;
  actor_.sample(observation, sample ? &rng_ : nullptr, result);
  action = result.actions.col(0);
}

void OffPolicyAgent::warmup_actions(const Matrix<Real>&, Matrix<Real>& actions) {
  // Uniform random actions fill the buffer before the policy means anything.
  for (Eigen::Index k = 0; k < actions.size(); ++k) actions.data()[k] = static_cast<Real>(rng_.uniform(-1.0, 1.0));
}

void OffPolicyAgent::training_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  ActorSample result;
  actor_.sample(observations, &rng_, result);
  actions = result.actions;
}

void OffPolicyAgent::evaluation_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  ActorSample result;
  actor_.sample(observations, nullptr, result);
  actions = result.actions;
}

std::span<const double> OffPolicyAgent::act_batch(std::span<const double> obs, int num_envs, harness::ActMode mode) {
  const bool training = mode == harness::ActMode::Training;
  if (num_envs < 1 || obs.size() != static_cast<std::size_t>(observation_size_) * static_cast<std::size_t>(num_envs)) {
    throw std::invalid_argument(name_ + ": act_batch() got " + std::to_string(obs.size()) + " observation values for " +
                                std::to_string(num_envs) + " envs of " + std::to_string(observation_size_));
  }
  if (training && num_envs != num_envs_) {
    throw std::invalid_argument(name_ + ": a training batch of " + std::to_string(num_envs) +
                                " envs, but the agent was built for num_envs = " + std::to_string(num_envs_));
  }
  Matrix<Real>& observations = training ? pending_observations_ : evaluation_observations_;
  Matrix<Real>& actions = training ? pending_actions_ : evaluation_actions_;
  // Row-major num_envs x obs_dim is column-major obs_dim x num_envs: a column per env.
  observations = Eigen::Map<const Eigen::MatrixXd>(obs.data(), observation_size_, num_envs).cast<Real>();
  actions.resize(actor_.action_size(), num_envs);
  if (!training) {
    evaluation_actions(observations, actions);
  } else if (training_steps_ < config_.at("start_steps").get<long long>()) {
    warmup_actions(observations, actions);
  } else {
    training_actions(observations, actions);
  }
  const std::size_t action_size = static_cast<std::size_t>(actor_.action_size());
  actions_.resize(action_size * static_cast<std::size_t>(num_envs));
  for (int env = 0; env < num_envs; ++env) {
    to_env_action(actions.col(env), std::span<double>(actions_).subspan(static_cast<std::size_t>(env) * action_size,
                                                                        action_size));
  }
  return actions_;
}

void OffPolicyAgent::observe_batch(const harness::TransitionBatch& batch) {
  if (batch.num_envs != num_envs_ || pending_observations_.cols() != num_envs_) {
    throw std::logic_error(name_ + ": observe_batch() of " + std::to_string(batch.num_envs) +
                           " envs without a training act_batch() for num_envs = " + std::to_string(num_envs_));
  }
  const std::size_t obs_size = static_cast<std::size_t>(observation_size_);
  for (int env = 0; env < num_envs_; ++env) {
    const std::size_t e = static_cast<std::size_t>(env);
    next_observation_ =
        Eigen::Map<const Eigen::VectorXd>(batch.next_obs.data() + e * obs_size, observation_size_).cast<Real>();
    StoredTransition stored{static_cast<Real>(batch.rewards[e]), static_cast<Real>(batch.costs[e]),
                            batch.terminated[e] != 0};
    adjust_stored_transition(stored, env);
    replay_.store(pending_observations_.col(env), replay_action(env), stored.reward, stored.cost, next_observation_,
                  stored.terminal);
    observed_step(pending_observations_.col(env), pending_actions_.col(env), stored, next_observation_);
    episode_costs_[e] += batch.costs[e];
    if (batch.episode_over(env)) {
      epoch_cost_sum_ += episode_costs_[e];
      ++epoch_episodes_;
      episode_costs_[e] = 0.0;
    }
  }
  for (int env = 0; env < num_envs_; ++env) count_env_step();
}

void OffPolicyAgent::count_env_step() {
  ++training_steps_;
  const long long update_every = config_.at("update_every").get<long long>();
  if (training_steps_ >= config_.at("update_after").get<long long>() && training_steps_ % update_every == 0) {
    update_credit_ += static_cast<double>(update_every) * setting("updates_per_step");
    while (update_credit_ >= 1.0) {
      gradient_step();
      update_credit_ -= 1.0;
    }
  }
  if (training_steps_ % config_.at("steps_per_epoch").get<long long>() == 0) {
    end_epoch({epoch_episodes_, epoch_episodes_ > 0 ? epoch_cost_sum_ / epoch_episodes_ : 0.0});
    epoch_cost_sum_ = 0.0;
    epoch_episodes_ = 0;
  }
}

void OffPolicyAgent::gradient_step() {
  replay_.sample(config_.at("batch_size").get<int>(), rng_, batch_);
  actor_.sample(batch_.next_observations, &rng_, next_sample_);
  update_critics(batch_, next_sample_);
  ++gradient_steps_;
  if (gradient_steps_ % config_.at("policy_delay").get<long long>() == 0) update_actor(batch_);
  update_safety_weights(batch_);
  const Real tau = static_cast<Real>(setting("tau"));
  reward_critic_1_.update_target(tau);
  reward_critic_2_.update_target(tau);
  update_safety_targets(tau);
}

void OffPolicyAgent::update_critics(const ReplayBatch& batch, const ActorSample& next) {
  const Real gamma = static_cast<Real>(setting("gamma"));
  const Real alpha = static_cast<Real>(temperature_.value());
  RowVector<Real> target_1;
  RowVector<Real> target_2;
  tasks_.run([&] { target_1 = reward_critic_1_.target_value(batch.next_observations, next.actions); },
             [&] { target_2 = reward_critic_2_.target_value(batch.next_observations, next.actions); });
  const RowVector<Real> target =
      soft_q_target(critic_reward(batch), batch.terminals, target_1, target_2, next.log_probs, gamma, alpha);
  const Real scale = Real(2) / static_cast<Real>(batch.rewards.size());  // d/dQ of mean((Q - y)^2)
  const Real max_grad_norm = static_cast<Real>(setting("max_grad_norm"));
  const auto fit = [&](QNetwork& critic) {
    QNetwork::Evaluation evaluation;
    const RowVector<Real>& value = critic.value(batch.observations, batch.actions, evaluation);
    critic.backward(evaluation, scale * (value - target));
    critic.step(max_grad_norm);
  };
  // The agent's own critics learn from the same batch and a', apart from the reward critics: the longest task first.
  tasks_.run([&] { update_safety_critics(batch, next); }, [&] { fit(reward_critic_1_); },
             [&] { fit(reward_critic_2_); });
}

void OffPolicyAgent::update_actor(const ReplayBatch& batch) {
  actor_.sample(batch.observations, &rng_, current_sample_);
  QNetwork::Evaluation first;
  QNetwork::Evaluation second;
  const RowVector<Real>* q1_values = nullptr;
  const RowVector<Real>* q2_values = nullptr;
  tasks_.run([&] { q1_values = &reward_critic_1_.value(batch.observations, current_sample_.actions, first); },
             [&] { q2_values = &reward_critic_2_.value(batch.observations, current_sample_.actions, second); });
  const RowVector<Real>& q1 = *q1_values;
  const RowVector<Real>& q2 = *q2_values;
  const Real per_sample = Real(1) / static_cast<Real>(q1.size());
  // d/da of -mean(min(Q1, Q2)): the smaller critic's gradient, per sample.
  RowVector<Real> first_weight = RowVector<Real>::Zero(q1.size());
  RowVector<Real> second_weight = RowVector<Real>::Zero(q1.size());
  for (Eigen::Index k = 0; k < q1.size(); ++k) (q1[k] <= q2[k] ? first_weight : second_weight)[k] = -per_sample;
  Matrix<Real> first_gradient;
  Matrix<Real> second_gradient;
  tasks_.run([&] { first_gradient = reward_critic_1_.action_gradient(first, first_weight); },
             [&] { second_gradient = reward_critic_2_.action_gradient(second, second_weight); });
  Matrix<Real> action_gradient = first_gradient + second_gradient;
  add_actor_safety_gradient(batch, current_sample_, action_gradient);
  const Real scale = actor_loss_scale();
  action_gradient /= scale;
  const RowVector<Real> log_prob_gradient =
      RowVector<Real>::Constant(q1.size(), static_cast<Real>(temperature_.value()) * per_sample / scale);
  actor_.backward(current_sample_, action_gradient, log_prob_gradient);
  add_actor_regularizer_gradient(batch);
  const Real max_grad_norm = static_cast<Real>(setting("max_grad_norm"));
  if (max_grad_norm > 0) nn::clip_gradient_norm(actor_.parameters(), max_grad_norm);
  actor_optimizer_.step(actor_.parameters());
  actor_.parameters().zero_gradients();
  temperature_.update(static_cast<double>(current_sample_.log_probs.mean()));
}

void OffPolicyAgent::copy_learned_state(const OffPolicyAgent& source) {
  if (source.actor_.parameters().size() != actor_.parameters().size() ||
      source.reward_critic_1_.parameters().size() != reward_critic_1_.parameters().size()) {
    throw std::invalid_argument(name_ + ": cannot start from the '" + source.name_ +
                                "' agent: its networks have other shapes (same env and hidden_sizes needed)");
  }
  actor_.parameters().values = source.actor_.parameters().values;
  reward_critic_1_ = source.reward_critic_1_;
  reward_critic_2_ = source.reward_critic_2_;
  temperature_ = source.temperature_;
}

void OffPolicyAgent::serialize(harness::StateArchive& archive) {
  archive.section("off_policy_agent");
  archive.expect_string(name_, "agent");
  archive.rng(rng_);
  nn::serialize_values(archive, actor_.parameters().values, "actor parameters");
  actor_optimizer_.serialize(archive);
  reward_critic_1_.serialize(archive);
  reward_critic_2_.serialize(archive);
  temperature_.serialize(archive);
  replay_.serialize(archive);
  archive.integer(training_steps_);
  archive.integer(gradient_steps_);
  archive.f64(update_credit_);
  for (double& cost : episode_costs_) archive.f64(cost);
  archive.f64(epoch_cost_sum_);
  archive.integer(epoch_episodes_);
  serialize_algorithm(archive);
}

}  // namespace safegym::baselines::offpolicy
