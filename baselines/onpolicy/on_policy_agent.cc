#include "baselines/onpolicy/on_policy_agent.h"

#include <cmath>
#include <stdexcept>

#include "baselines/onpolicy/critic_fit.h"

namespace safegym::baselines::onpolicy {
namespace {

// The agent's generator is seeded apart from the env's (which reset(seed) seeds with the seed itself).
constexpr std::uint64_t kAgentSeedSalt = 0x5851F42D4C957F2DULL;

std::vector<int> hidden_sizes(const harness::Json& config) {
  return config.at("hidden_sizes").get<std::vector<int>>();
}

nn::AdamSettings adam_with_rate(const harness::Json& config, const char* key) {
  nn::AdamSettings settings;
  settings.learning_rate = config.contains(key) ? config.at(key).get<double>() : 0.0;
  return settings;
}

int observation_size(const Space& space) {
  if (!std::holds_alternative<Box>(space)) {
    throw std::invalid_argument("on-policy agents need a Box observation space");
  }
  return static_cast<int>(flat_size(space));
}

}  // namespace

OnPolicyAgent::OnPolicyAgent(std::string name, const harness::AgentContext& context, harness::Json config)
    : name_(std::move(name)),
      config_(std::move(config)),
      cost_limit_(config_.contains("cost_limit") && !config_.at("cost_limit").is_null()
                      ? config_.at("cost_limit").get<double>()
                      : context.spec.cost_limit),
      budget_epochs_(0),
      rng_(context.seed ^ kAgentSeedSalt),
      normalizer_(observation_size(context.observation_space), config_.at("normalize_obs").get<bool>()),
      policy_(nn::make_policy<Real>(context.action_space,
                                    {observation_size(context.observation_space), hidden_sizes(config_),
                                     nn::parse_activation(config_.at("activation").get<std::string>()),
                                     config_.at("init_log_std").get<double>()},
                                    rng_)),
      reward_critic_(observation_size(context.observation_space), hidden_sizes(config_),
                     nn::parse_activation(config_.at("activation").get<std::string>()), rng_),
      cost_critic_(observation_size(context.observation_space), hidden_sizes(config_),
                   nn::parse_activation(config_.at("activation").get<std::string>()), rng_),
      policy_optimizer_(policy_->parameters().size(), adam_with_rate(config_, "actor_lr")),
      reward_critic_optimizer_(reward_critic_.parameters().size(), adam_with_rate(config_, "critic_lr")),
      cost_critic_optimizer_(cost_critic_.parameters().size(), adam_with_rate(config_, "critic_lr")),
      buffer_(config_.at("steps_per_epoch").get<int>(), observation_size(context.observation_space),
              policy_->action_size(), {setting("gamma"), setting("gae_lambda")},
              {setting("cost_gamma"), setting("cost_gae_lambda")}),
      pending_action_(static_cast<std::size_t>(policy_->action_size())),
      action_(flat_size(context.action_space)) {
  const long long steps_per_epoch = config_.at("steps_per_epoch").get<long long>();
  if (config_.value("lr_decay", false) && context.budget_steps > 0) {
    budget_epochs_ = (context.budget_steps + steps_per_epoch - 1) / steps_per_epoch;
  }
}

Real OnPolicyAgent::critic_value(nn::ValueFunction<Real>& critic, std::span<const double> obs) {
  normalizer_.normalize(obs, scratch_observation_);
  return critic.value(scratch_observation_);
}

std::span<const double> OnPolicyAgent::act(std::span<const double> obs, harness::ActMode mode) {
  const bool training = mode == harness::ActMode::Training;
  if (training) normalizer_.update(obs);
  normalizer_.normalize(obs, pending_observation_);
  pending_log_prob_ = policy_->act(pending_observation_, training ? &rng_ : nullptr, pending_action_);
  if (training) {
    pending_reward_value_ = reward_critic_.value(pending_observation_);
    pending_cost_value_ = cost_critic_.value(pending_observation_);
  }
  for (std::size_t j = 0; j < action_.size(); ++j) action_[j] = static_cast<double>(pending_action_[j]);
  return action_;
}

void OnPolicyAgent::observe(const harness::Transition& transition) {
  buffer_.store(pending_observation_, pending_action_, pending_log_prob_, static_cast<Real>(transition.reward),
                static_cast<Real>(transition.cost), pending_reward_value_, pending_cost_value_);
  episode_cost_ += transition.cost;
  ++episode_length_;
  const bool episode_over = transition.terminated || transition.truncated;
  if (episode_over) {
    finish_path(transition.next_obs, transition.terminated);
    epoch_cost_sum_ += episode_cost_;
    epoch_length_sum_ += static_cast<double>(episode_length_);
    ++epoch_episodes_;
    episode_cost_ = 0.0;
    episode_length_ = 0;
  }
  if (buffer_.full()) {
    // The epoch cuts the running episode: bootstrap it from the critics, as at a time limit.
    if (!episode_over) finish_path(transition.next_obs, false);
    end_epoch();
  }
}

void OnPolicyAgent::finish_path(std::span<const double> next_obs, bool terminal) {
  if (terminal) {
    buffer_.finish_path(0, 0);
  } else {
    buffer_.finish_path(critic_value(reward_critic_, next_obs), critic_value(cost_critic_, next_obs));
  }
}

void OnPolicyAgent::end_epoch() {
  EpochSummary summary = last_summary_;
  summary.epoch = epoch_;
  summary.episodes = epoch_episodes_;
  if (epoch_episodes_ > 0) {
    summary.mean_episode_cost = epoch_cost_sum_ / epoch_episodes_;
    summary.mean_episode_length = epoch_length_sum_ / epoch_episodes_;
  } else if (epoch_ == 0) {
    // No episode ended in the first epoch: the running one is the only evidence.
    summary.mean_episode_cost = episode_cost_;
    summary.mean_episode_length = static_cast<double>(episode_length_);
  }
  if (budget_epochs_ > 0) {
    const double remaining = std::max(0.0, 1.0 - static_cast<double>(epoch_) / static_cast<double>(budget_epochs_));
    policy_optimizer_.set_learning_rate(setting("actor_lr") * remaining);
  }
  update(buffer_.batch(), summary);
  buffer_.clear();
  last_summary_ = summary;
  epoch_cost_sum_ = epoch_length_sum_ = 0.0;
  epoch_episodes_ = 0;
  ++epoch_;
}

PpoSettings OnPolicyAgent::ppo_settings() const {
  PpoSettings settings;
  settings.update_iters = config_.at("update_iters").get<int>();
  settings.minibatch_size = config_.at("minibatch_size").get<int>();
  settings.clip_ratio = config_.value("clip_ratio", 0.2);
  settings.target_kl = setting("target_kl");
  settings.max_grad_norm = setting("max_grad_norm");
  settings.critic_l2 = setting("critic_l2");
  return settings;
}

PpoUpdateStats OnPolicyAgent::run_ppo_update(const RolloutBatch& batch, const RowVector<Real>& advantages,
                                             const AfterPolicyStep& after_policy_step) {
  return ppo_update({*policy_, policy_optimizer_, reward_critic_, reward_critic_optimizer_, &cost_critic_,
                     &cost_critic_optimizer_},
                    batch, advantages, ppo_settings(), rng_, after_policy_step);
}

void OnPolicyAgent::fit_critics(const RolloutBatch& batch) {
  const CriticSettings critic_settings{setting("max_grad_norm"), setting("critic_l2")};
  const int passes = config_.at("update_iters").get<int>();
  const int minibatch = config_.at("minibatch_size").get<int>();
  fit_critic(reward_critic_, reward_critic_optimizer_, batch.observations, batch.reward_returns, passes, minibatch,
             critic_settings, rng_);
  fit_critic(cost_critic_, cost_critic_optimizer_, batch.observations, batch.cost_returns, passes, minibatch,
             critic_settings, rng_);
}

RowVector<Real> OnPolicyAgent::standardized_reward_advantages(const RolloutBatch& batch) const {
  const RowVector<Real>& advantages = batch.reward_advantages;
  if (!config_.at("standardize_advantages").get<bool>()) return advantages;
  const Real mean = advantages.mean();
  const Real std = std::sqrt((advantages.array() - mean).square().mean());
  return ((advantages.array() - mean) / (std + Real(1e-8))).matrix();
}

RowVector<Real> OnPolicyAgent::centred_cost_advantages(const RolloutBatch& batch) const {
  const RowVector<Real>& advantages = batch.cost_advantages;
  if (!config_.at("standardize_advantages").get<bool>()) return advantages;
  return (advantages.array() - advantages.mean()).matrix();
}

RowVector<Real> OnPolicyAgent::penalized_advantages(const RolloutBatch& batch, double lambda, bool normalize) const {
  const Real penalty = static_cast<Real>(lambda);
  RowVector<Real> advantages = standardized_reward_advantages(batch) - penalty * centred_cost_advantages(batch);
  if (normalize) advantages /= Real(1) + penalty;
  return advantages;
}

void OnPolicyAgent::save(harness::StateWriter& out) const {
  out.section("on_policy_agent");
  out.write_string(name_);
  out.write_rng(rng_);
  normalizer_.save(out);
  nn::save_values(out, policy_->parameters().values);
  nn::save_values(out, reward_critic_.parameters().values);
  nn::save_values(out, cost_critic_.parameters().values);
  policy_optimizer_.save(out);
  reward_critic_optimizer_.save(out);
  cost_critic_optimizer_.save(out);
  buffer_.save(out);
  out.write_f64(episode_cost_);
  out.write_i64(episode_length_);
  out.write_f64(epoch_cost_sum_);
  out.write_f64(epoch_length_sum_);
  out.write_i64(epoch_episodes_);
  out.write_f64(last_summary_.mean_episode_cost);
  out.write_f64(last_summary_.mean_episode_length);
  out.write_i64(epoch_);
  save_algorithm(out);
}

void OnPolicyAgent::load(harness::StateReader& in) {
  in.section("on_policy_agent");
  const std::string saved = in.read_string();
  if (saved != name_) in.fail("a '" + saved + "' agent, expected '" + name_ + "'");
  in.read_rng(rng_);
  normalizer_.load(in);
  nn::load_values(in, policy_->parameters().values, "policy parameters");
  nn::load_values(in, reward_critic_.parameters().values, "reward critic parameters");
  nn::load_values(in, cost_critic_.parameters().values, "cost critic parameters");
  policy_optimizer_.load(in);
  reward_critic_optimizer_.load(in);
  cost_critic_optimizer_.load(in);
  buffer_.load(in);
  episode_cost_ = in.read_f64();
  episode_length_ = in.read_i64();
  epoch_cost_sum_ = in.read_f64();
  epoch_length_sum_ = in.read_f64();
  epoch_episodes_ = static_cast<int>(in.read_i64());
  last_summary_.mean_episode_cost = in.read_f64();
  last_summary_.mean_episode_length = in.read_f64();
  epoch_ = in.read_i64();
  load_algorithm(in);
}

}  // namespace safegym::baselines::onpolicy
