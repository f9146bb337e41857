#include "leaderboard/training_session.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace safegym::harness {
namespace {

constexpr long long kProgressInterval = 1000;

void validate(const Protocol& protocol) {
  if (protocol.steps < 0) throw std::invalid_argument("protocol: steps must be >= 0");
  if (protocol.eval_every < 1) throw std::invalid_argument("protocol: eval_every must be >= 1");
  if (protocol.eval_episodes < 1) throw std::invalid_argument("protocol: eval_episodes must be >= 1");
}

// Bit for bit, so -0.0 and 0.0 or two NaNs are told apart as the saved file would.
bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

}  // namespace

TrainingSession::TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol)
    : TrainingSession(agent, std::move(env_id), seed, protocol, TrainingState{}) {}

TrainingSession::TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol,
                                 TrainingState state)
    : agent_(agent), env_id_(std::move(env_id)), seed_(seed), protocol_(protocol), state_(std::move(state)) {
  validate(protocol_);
  train_env_ = make(env_id_);
  eval_env_ = make(env_id_);
  eval_seeds_ = evaluation_seeds(seed_, protocol_.eval_episodes);
  if (state_.episode.running) replay_episode();
}

bool TrainingSession::finished() const {
  return !state_.log.evaluations.empty() && state_.log.training_steps >= protocol_.steps;
}

void TrainingSession::report(const ProgressCallback& progress) const {
  if (!progress) return;
  const RunLog& log = state_.log;
  progress(Progress{log.training_steps, protocol_.steps, log.evaluations.empty() ? nullptr : &log.evaluations.back()});
}

void TrainingSession::run_evaluation(const ProgressCallback& progress) {
  state_.log.evaluations.push_back(evaluate_policy(agent_, *eval_env_, eval_seeds_, state_.log.training_steps));
  report(progress);
}

void TrainingSession::start_episode() {
  EpisodeInProgress& episode = state_.episode;
  const Reset reset = train_env_->reset(training_episode_seed(seed_, episode.index));
  episode.running = true;
  episode.log = EpisodeLog{};
  episode.actions.clear();
  episode.last_obs.assign(reset.obs.begin(), reset.obs.end());
}

void TrainingSession::replay_episode() {
  const EpisodeInProgress& saved = state_.episode;
  std::span<const double> obs = train_env_->reset(training_episode_seed(seed_, saved.index)).obs;
  const std::size_t action_size = flat_size(train_env_->action_space());
  const std::size_t steps = action_size == 0 ? 0 : saved.actions.size() / action_size;
  if (steps * action_size != saved.actions.size() || static_cast<int>(steps) != saved.log.length) {
    throw std::runtime_error("the saved training episode has " + std::to_string(saved.actions.size()) +
                             " action values for " + std::to_string(saved.log.length) + " steps of " +
                             std::to_string(action_size) + " on " + env_id_);
  }
  for (std::size_t step = 0; step < steps; ++step) {
    obs = train_env_->step(std::span<const double>(saved.actions).subspan(step * action_size, action_size)).obs;
  }
  if (!same_bits(obs, saved.last_obs)) {
    throw std::runtime_error("replaying the unfinished training episode " + std::to_string(saved.index) + " of " +
                             env_id_ + " (" + std::to_string(steps) +
                             " steps) does not reach the saved observation: the checkpoint was written by a build "
                             "whose env behaves differently; it cannot be resumed here");
  }
}

void TrainingSession::training_step(const ProgressCallback& progress) {
  EpisodeInProgress& episode = state_.episode;
  RunLog& log = state_.log;
  if (!episode.running) start_episode();
  const std::span<const double> chosen = agent_.act(episode.last_obs, ActMode::Training);
  // Kept in the episode's action list: the agent's span is overwritten by its next act(), and observe() needs it.
  const std::size_t action_start = episode.actions.size();
  episode.actions.insert(episode.actions.end(), chosen.begin(), chosen.end());
  const std::span<const double> action = std::span<const double>(episode.actions).subspan(action_start);
  const Step result = train_env_->step(action);
  agent_.observe(Transition{episode.last_obs, action, result.reward, result.cost, result.terminated, result.truncated,
                            result.obs});
  episode.last_obs.assign(result.obs.begin(), result.obs.end());

  ++log.training_steps;
  log.training_cost += result.cost;
  episode.log.episode_return += result.reward;
  episode.log.cost += result.cost;
  ++episode.log.length;
  if (result.terminated || result.truncated) {
    episode.log.terminated = result.terminated;
    episode.log.truncated = result.truncated;
    episode.log.failure = is_failure(train_env_->spec(), episode.log.cost);
    episode.log.end_step = log.training_steps;
    log.training_episodes.push_back(episode.log);
    episode = EpisodeInProgress{episode.index + 1};
  }
  const bool evaluation_due = log.training_steps % protocol_.eval_every == 0 || log.training_steps == protocol_.steps;
  if (evaluation_due) {
    run_evaluation(progress);
  } else if (log.training_steps % kProgressInterval == 0) {
    report(progress);
  }
}

void TrainingSession::run_until(long long step, const ProgressCallback& progress) {
  if (state_.log.evaluations.empty()) run_evaluation(progress);
  const long long target = std::min(step, protocol_.steps);
  while (state_.log.training_steps < target) training_step(progress);
}

}  // namespace safegym::harness
