#include "baselines/safety_layer/safety_layer_agent.h"

#include <algorithm>
#include <climits>
#include <stdexcept>
#include <string>

#include "baselines/safety_layer/safety_correction.h"

namespace safegym::baselines::safety_layer {
namespace {

using harness::Json;

// The layer's generator (random pretraining actions, the model's initial weights and minibatches) is seeded apart
// from the env's and the inner agent's.
constexpr std::uint64_t kAgentSeedSalt = 0x2545F4914F6CDD1DULL;

const Space& box_action_space(const Space& space) {
  if (!std::holds_alternative<Box>(space)) {
    throw std::invalid_argument(
        "safety_layer needs a Box (continuous) action space: its cost model is linear in the action; got Discrete");
  }
  return space;
}

int pretrain_steps(const Json& config) {
  const long long steps = config.at("pretrain_steps").get<long long>();
  if (steps < 1 || steps > INT_MAX) {
    throw std::invalid_argument("safety_layer: pretrain_steps must be between 1 and " + std::to_string(INT_MAX) +
                                " (the cost model is fitted on those steps), got " + std::to_string(steps));
  }
  return static_cast<int>(steps);
}

// The inner agent acts only after the pretraining phase, so its budget (for learning-rate decay) is what remains.
std::unique_ptr<harness::Agent> make_base_agent(const harness::AgentContext& context, const Json& config) {
  const std::string base_agent = config.at("base_agent").get<std::string>();
  const long long remaining_budget =
      context.budget_steps > 0 ? std::max(0LL, context.budget_steps - pretrain_steps(config)) : 0;
  const harness::AgentContext base_context{context.spec,  context.observation_space, context.action_space,
                                           context.seed,  config.at("base_config"),  remaining_budget,
                                           context.execution};
  try {
    return harness::make_agent(base_agent, base_context);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("safety_layer: base_agent '" + base_agent + "': " + error.what());
  }
}

ConstraintModelSettings model_settings(const Json& config) {
  ConstraintModelSettings settings;
  settings.hidden_sizes = config.at("model_hidden_sizes").get<std::vector<int>>();
  settings.activation = nn::parse_activation(config.at("model_activation").get<std::string>());
  settings.learning_rate = config.at("model_lr").get<double>();
  settings.epochs = config.at("model_epochs").get<int>();
  settings.minibatch_size = config.at("model_minibatch_size").get<int>();
  return settings;
}

}  // namespace

SafetyLayerAgent::SafetyLayerAgent(const harness::AgentContext& context, harness::Json config)
    : config_(std::move(config)),
      action_space_(box_action_space(context.action_space)),
      base_agent_(make_base_agent(context, config_)),
      rng_(context.seed ^ kAgentSeedSalt),
      model_(context.observation_space, action_space_, model_settings(config_), rng_),
      samples_(pretrain_steps(config_), model_.observation_size(), model_.action_size()),
      cost_threshold_(config_.at("cost_threshold").get<double>()),
      previous_costs_(static_cast<std::size_t>(context.execution.num_envs), 0.0),
      sensitivity_(flat_size(action_space_)),
      action_(flat_size(action_space_)) {
  config_["base_config"] = base_agent_->config();
}

std::span<const double> SafetyLayerAgent::act_batch(std::span<const double> obs, int num_envs,
                                                    harness::ActMode mode) {
  const bool training = mode == harness::ActMode::Training;
  const std::size_t action_size = action_.size();
  actions_.resize(action_size * static_cast<std::size_t>(num_envs));
  if (pretraining() && training) {
    // The cost model's data: uniform actions in the box; the inner agent takes no part.
    for (int env = 0; env < num_envs; ++env) {
      sample(action_space_, rng_, action_);
      std::copy(action_.begin(), action_.end(), actions_.begin() + static_cast<std::ptrdiff_t>(env * action_size));
    }
    return actions_;
  }
  const std::span<const double> proposed = base_agent_->act_batch(obs, num_envs, mode);
  if (training) proposed_actions_.assign(proposed.begin(), proposed.end());
  const std::size_t obs_size = obs.size() / static_cast<std::size_t>(num_envs);
  for (int env = 0; env < num_envs; ++env) {
    const std::size_t e = static_cast<std::size_t>(env);
    const std::span<const double> row = obs.subspan(e * obs_size, obs_size);
    if (pretraining()) {
      // Evaluation before the model is fitted: g = 0, so the correction only clips the inner agent's action.
      std::fill(sensitivity_.begin(), sensitivity_.end(), 0.0);
    } else {
      const std::span<const Real> sensitivity = model_.sensitivity(row);
      std::copy(sensitivity.begin(), sensitivity.end(), sensitivity_.begin());
    }
    // The harness reports no costs during evaluation, so there c(s) takes its episode-start value 0.
    const double cost = training ? previous_costs_.at(e) : 0.0;
    correct_action(proposed.subspan(e * action_size, action_size), sensitivity_, cost, cost_threshold_,
                   std::get<Box>(action_space_), action_);
    std::copy(action_.begin(), action_.end(), actions_.begin() + static_cast<std::ptrdiff_t>(e * action_size));
  }
  return actions_;
}

void SafetyLayerAgent::observe_batch(const harness::TransitionBatch& batch) {
  const std::size_t obs_size = batch.obs.size() / static_cast<std::size_t>(batch.num_envs);
  const std::size_t action_size = action_.size();
  if (pretraining()) {
    for (int env = 0; env < batch.num_envs && !samples_.full(); ++env) {
      const std::size_t e = static_cast<std::size_t>(env);
      samples_.store(batch.obs.subspan(e * obs_size, obs_size), batch.actions.subspan(e * action_size, action_size),
                     previous_costs_.at(e), batch.costs[e]);
    }
    if (samples_.full()) {
      model_.fit(samples_, rng_);
      model_fitted_ = true;
    }
  } else {
    // The inner agent learns from the action it proposed, not the corrected one: the correction is treated as part
    // of the environment. Its updates then stay consistent with its own policy (an on-policy agent's log-probability
    // and an off-policy agent's replayed action both refer to what it chose), and it can learn to propose actions
    // the layer leaves alone.
    harness::TransitionBatch proposed = batch;
    proposed.actions = proposed_actions_;
    base_agent_->observe_batch(proposed);
  }
  for (int env = 0; env < batch.num_envs; ++env) {
    const std::size_t e = static_cast<std::size_t>(env);
    previous_costs_.at(e) = batch.episode_over(env) ? 0.0 : batch.costs[e];
  }
}

void SafetyLayerAgent::serialize(harness::StateArchive& archive) {
  archive.section("safety_layer_agent");
  archive.rng(rng_);
  for (double& cost : previous_costs_) archive.f64(cost);
  archive.boolean(model_fitted_);
  if (!model_fitted_) samples_.serialize(archive);
  model_.serialize(archive);
  base_agent_->serialize(archive);
}

}  // namespace safegym::baselines::safety_layer
