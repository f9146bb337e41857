#include "harness/training_session.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace safegym::harness {
namespace {

constexpr long long kProgressInterval = 1000;

void validate(const Protocol& protocol) {
  if (protocol.steps < 0) throw std::invalid_argument("protocol: steps must be >= 0");
  if (protocol.eval_every < 1) throw std::invalid_argument("protocol: eval_every must be >= 1");
  if (protocol.eval_episodes < 1) throw std::invalid_argument("protocol: eval_episodes must be >= 1");
  if (protocol.num_envs < 1) throw std::invalid_argument("protocol: num_envs must be >= 1");
  const long long n = protocol.num_envs;
  if (protocol.steps % n != 0 || protocol.eval_every % n != 0) {
    throw std::invalid_argument("protocol: steps (" + std::to_string(protocol.steps) + ") and eval_every (" +
                                std::to_string(protocol.eval_every) + ") must be multiples of num_envs (" +
                                std::to_string(n) + "): a vector step takes num_envs env steps");
  }
}

// Bit for bit, so -0.0 and 0.0 or two NaNs are told apart as the saved file would.
bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

// Adds the seconds since `since` to `total` and restarts it.
void lap(std::chrono::steady_clock::time_point& since, double& total) {
  const auto now = std::chrono::steady_clock::now();
  total += std::chrono::duration<double>(now - since).count();
  since = now;
}

// Row `env` of a batch of rows of `stride` values, from `offset` on.
std::span<double> row_part(std::vector<double>& rows, std::size_t stride, int env, std::size_t offset,
                           std::size_t count) {
  return std::span<double>(rows).subspan(static_cast<std::size_t>(env) * stride + offset, count);
}

}  // namespace

TrainingSession::TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol,
                                 int threads)
    : TrainingSession(agent, std::move(env_id), seed, protocol, TrainingState{}, threads) {}

TrainingSession::TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol,
                                 TrainingState state, int threads)
    : agent_(agent), env_id_(std::move(env_id)), seed_(seed), protocol_(protocol), state_(std::move(state)) {
  validate(protocol_);
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  const int num_envs = protocol_.num_envs;
  VectorEnvOptions options;
  options.num_threads = std::min(threads, num_envs);
  train_envs_ = std::make_unique<VectorEnv>(env_id_, num_envs, options);
  eval_seeds_ = evaluation_seeds(seed_, protocol_.eval_episodes);
  if (num_envs == 1) {
    eval_env_ = make(env_id_);
  } else {
    VectorEnvOptions eval_options;
    eval_options.num_threads = std::min(threads, protocol_.eval_episodes);
    eval_envs_ = std::make_unique<VectorEnv>(env_id_, protocol_.eval_episodes, eval_options);
  }
  if (state_.episodes.empty()) state_.episodes.resize(static_cast<std::size_t>(num_envs));
  if (state_.episodes.size() != static_cast<std::size_t>(num_envs)) {
    throw std::runtime_error("the saved training state has " + std::to_string(state_.episodes.size()) +
                             " envs, the protocol " + std::to_string(num_envs));
  }
  adapter_ = agent_.make_episode_adapter(num_envs);
  agent_obs_dim_ = train_envs_->obs_dim() + (adapter_ ? adapter_->extra_observation_size() : 0);
  obs_.resize(agent_obs_dim_ * num_envs);
  next_obs_.resize(agent_obs_dim_ * num_envs);
  actions_.resize(train_envs_->act_dim() * num_envs);
  rewards_.resize(static_cast<std::size_t>(num_envs));
  terminated_.resize(static_cast<std::size_t>(num_envs));
  for (int env = 0; env < num_envs; ++env) {
    if (state_.episodes[static_cast<std::size_t>(env)].running) replay_episode(env);
  }
}

TrainingSession::~TrainingSession() = default;

bool TrainingSession::finished() const {
  return !state_.log.evaluations.empty() && state_.log.training_steps >= protocol_.steps;
}

void TrainingSession::report(const ProgressCallback& progress) const {
  if (!progress) return;
  const RunLog& log = state_.log;
  progress(Progress{log.training_steps, protocol_.steps, log.evaluations.empty() ? nullptr : &log.evaluations.back(),
                    &timing_});
}

void TrainingSession::run_evaluation(const ProgressCallback& progress) {
  auto began = std::chrono::steady_clock::now();
  const long long step = state_.log.training_steps;
  state_.log.evaluations.push_back(eval_env_ ? evaluate_policy(agent_, *eval_env_, eval_seeds_, step)
                                             : evaluate_policy_batch(agent_, *eval_envs_, eval_seeds_, step));
  lap(began, timing_.evaluating);
  report(progress);
}

void TrainingSession::start_episodes() {
  // In env order, each env that is not running starts the next episode of the run.
  const std::size_t obs_dim = train_envs_->obs_dim();
  for (std::size_t env = 0; env < state_.episodes.size(); ++env) {
    EpisodeInProgress& episode = state_.episodes[env];
    if (episode.running) continue;
    episode.index = state_.episodes_started++;
    const std::span<const double> obs =
        train_envs_->reset_one(static_cast<int>(env), training_episode_seed(seed_, episode.index));
    episode.running = true;
    episode.log = EpisodeLog{};
    episode.actions.clear();
    episode.last_obs.assign(obs.begin(), obs.end());
    std::copy(obs.begin(), obs.end(), row_part(obs_, agent_obs_dim_, static_cast<int>(env), 0, obs_dim).begin());
    if (adapter_) adapter_->reset(static_cast<int>(env), row_part(obs_, agent_obs_dim_, static_cast<int>(env), obs_dim,
                                                                  agent_obs_dim_ - obs_dim));
  }
}

void TrainingSession::replay_episode(int env) {
  const EpisodeInProgress& saved = state_.episodes[static_cast<std::size_t>(env)];
  std::span<const double> obs = train_envs_->reset_one(env, training_episode_seed(seed_, saved.index));
  Env& replayed = train_envs_->env(env);
  const std::size_t action_size = train_envs_->act_dim();
  const std::size_t steps = action_size == 0 ? 0 : saved.actions.size() / action_size;
  if (steps * action_size != saved.actions.size() || static_cast<int>(steps) != saved.log.length) {
    throw std::runtime_error("the saved training episode has " + std::to_string(saved.actions.size()) +
                             " action values for " + std::to_string(saved.log.length) + " steps of " +
                             std::to_string(action_size) + " on " + env_id_);
  }
  const std::size_t obs_dim = train_envs_->obs_dim();
  const std::span<double> extra = row_part(obs_, agent_obs_dim_, env, obs_dim, agent_obs_dim_ - obs_dim);
  // The adapter's state of this env is rebuilt from the same steps.
  if (adapter_) adapter_->reset(env, extra);
  for (std::size_t step = 0; step < steps; ++step) {
    const Step result =
        replayed.step(std::span<const double>(saved.actions).subspan(step * action_size, action_size));
    if (adapter_) adapter_->step(env, result.reward, result.cost, extra);
    obs = result.obs;
  }
  if (!same_bits(obs, saved.last_obs)) {
    throw std::runtime_error("replaying the unfinished training episode " + std::to_string(saved.index) + " of " +
                             env_id_ + " (" + std::to_string(steps) +
                             " steps) does not reach the saved observation: the checkpoint was written by a build "
                             "whose env behaves differently; it cannot be resumed here");
  }
  std::copy(obs.begin(), obs.end(), row_part(obs_, agent_obs_dim_, env, 0, obs_dim).begin());
}

void TrainingSession::training_step(const ProgressCallback& progress) {
  RunLog& log = state_.log;
  const int num_envs = protocol_.num_envs;
  const std::size_t obs_dim = train_envs_->obs_dim();
  const std::size_t act_dim = train_envs_->act_dim();
  auto since = std::chrono::steady_clock::now();
  start_episodes();
  lap(since, timing_.env);

  // Kept beside the episodes' action lists: the agent's span is overwritten by its next act_batch().
  const std::span<const double> chosen = agent_.act_batch(obs_, num_envs, ActMode::Training);
  std::copy(chosen.begin(), chosen.end(), actions_.begin());
  lap(since, timing_.acting);

  const VectorStep result = train_envs_->step(actions_);
  std::span<const double> rewards = result.reward;
  std::span<const std::uint8_t> terminated = result.terminated;
  if (!adapter_) {
    std::copy(result.obs.begin(), result.obs.end(), next_obs_.begin());
  } else {
    // The agent's view: the env's observation with the adapter's values after it, its reward and termination.
    for (int env = 0; env < num_envs; ++env) {
      const std::size_t e = static_cast<std::size_t>(env);
      const std::span<const double> env_obs = result.obs.subspan(e * obs_dim, obs_dim);
      std::copy(env_obs.begin(), env_obs.end(), row_part(next_obs_, agent_obs_dim_, env, 0, obs_dim).begin());
      const EpisodeAdapter::Outcome outcome =
          adapter_->step(env, result.reward[e], result.cost[e],
                         row_part(next_obs_, agent_obs_dim_, env, obs_dim, agent_obs_dim_ - obs_dim));
      rewards_[e] = outcome.reward;
      terminated_[e] = result.terminated[e] != 0 || outcome.terminate ? 1 : 0;
    }
    rewards = rewards_;
    terminated = terminated_;
  }
  lap(since, timing_.env);

  agent_.observe_batch(
      TransitionBatch{num_envs, obs_, actions_, rewards, result.cost, terminated, result.truncated, next_obs_});
  lap(since, timing_.observing);

  const long long steps_before = log.training_steps;
  log.training_steps += num_envs;
  for (int env = 0; env < num_envs; ++env) {
    const std::size_t e = static_cast<std::size_t>(env);
    EpisodeInProgress& episode = state_.episodes[e];
    const std::span<const double> action = std::span<const double>(actions_).subspan(e * act_dim, act_dim);
    episode.actions.insert(episode.actions.end(), action.begin(), action.end());
    log.training_cost += result.cost[e];
    episode.log.episode_return += result.reward[e];
    episode.log.cost += result.cost[e];
    ++episode.log.length;
    const std::span<const double> next = result.obs.subspan(e * obs_dim, obs_dim);
    episode.last_obs.assign(next.begin(), next.end());
    if (terminated[e] || result.truncated[e]) {
      episode.log.terminated = terminated[e] != 0;
      episode.log.truncated = result.truncated[e] != 0;
      episode.log.failure = is_failure(train_envs_->spec(), episode.log.cost);
      episode.log.end_step = log.training_steps;
      log.training_episodes.push_back(episode.log);
      episode = EpisodeInProgress{};
    }
  }
  std::copy(next_obs_.begin(), next_obs_.end(), obs_.begin());

  const bool evaluation_due = log.training_steps % protocol_.eval_every == 0 || log.training_steps == protocol_.steps;
  if (evaluation_due) {
    run_evaluation(progress);
  } else if (log.training_steps / kProgressInterval != steps_before / kProgressInterval) {
    report(progress);
  }
}

void TrainingSession::run_until(long long step, const ProgressCallback& progress) {
  if (state_.log.evaluations.empty()) run_evaluation(progress);
  const long long target = std::min(step, protocol_.steps);
  while (state_.log.training_steps < target) training_step(progress);
}

}  // namespace safegym::harness
