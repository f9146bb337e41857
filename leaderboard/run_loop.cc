#include "leaderboard/run_loop.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include <safegym/safegym.h>

namespace safegym::harness {
namespace {

constexpr long long kProgressInterval = 1000;
// Evaluation episode seeds come from a generator seeded with seed ^ kEvaluationSeedSalt.
constexpr std::uint64_t kEvaluationSeedSalt = 0xD1B54A32D192ED03ULL;

bool is_failure(const EnvSpec& spec, double episode_cost) { return spec.hard_constraint && episode_cost > 0.0; }

Evaluation evaluate(Agent& agent, Env& env, const std::vector<std::uint64_t>& seeds, long long step) {
  Evaluation evaluation{step, {}};
  for (const std::uint64_t seed : seeds) {
    std::span<const double> obs = env.reset(seed).obs;
    EpisodeLog episode;
    while (!episode.terminated && !episode.truncated) {
      const Step result = env.step(agent.act(obs, ActMode::Evaluation));
      episode.episode_return += result.reward;
      episode.cost += result.cost;
      ++episode.length;
      episode.terminated = result.terminated;
      episode.truncated = result.truncated;
      obs = result.obs;
    }
    episode.failure = is_failure(env.spec(), episode.cost);
    evaluation.episodes.push_back(episode);
  }
  return evaluation;
}

void validate(const Protocol& protocol) {
  if (protocol.steps < 0) throw std::invalid_argument("protocol: steps must be >= 0");
  if (protocol.eval_every < 1) throw std::invalid_argument("protocol: eval_every must be >= 1");
  if (protocol.eval_episodes < 1) throw std::invalid_argument("protocol: eval_episodes must be >= 1");
}

}  // namespace

std::vector<std::uint64_t> evaluation_seeds(std::uint64_t seed, int episodes) {
  Rng rng(seed ^ kEvaluationSeedSalt);
  std::vector<std::uint64_t> seeds(static_cast<std::size_t>(episodes));
  for (std::uint64_t& episode_seed : seeds) episode_seed = rng.next_u64();
  return seeds;
}

RunLog run_protocol(Agent& agent, const std::string& env_id, std::uint64_t seed, const Protocol& protocol,
                    const ProgressCallback& progress) {
  validate(protocol);
  const auto train_env = make(env_id);
  const auto eval_env = make(env_id);
  const std::vector<std::uint64_t> eval_seeds = evaluation_seeds(seed, protocol.eval_episodes);
  RunLog log;
  auto report = [&] {
    if (progress) {
      progress(
          Progress{log.training_steps, protocol.steps, log.evaluations.empty() ? nullptr : &log.evaluations.back()});
    }
  };
  auto run_evaluation = [&] {
    log.evaluations.push_back(evaluate(agent, *eval_env, eval_seeds, log.training_steps));
    report();
  };

  run_evaluation();
  // The observation is copied: the env's span is overwritten by the next step, and observe() needs both.
  std::vector<double> obs;
  std::vector<double> action;
  EpisodeLog episode;
  bool first_episode = true;
  while (log.training_steps < protocol.steps) {
    if (train_env->needs_reset()) {
      const Reset reset = first_episode ? train_env->reset(seed) : train_env->reset();
      obs.assign(reset.obs.begin(), reset.obs.end());
      first_episode = false;
      episode = EpisodeLog{};
    }
    const std::span<const double> chosen = agent.act(obs, ActMode::Training);
    action.assign(chosen.begin(), chosen.end());
    const Step result = train_env->step(action);
    agent.observe(Transition{obs, action, result.reward, result.cost, result.terminated, result.truncated, result.obs});
    obs.assign(result.obs.begin(), result.obs.end());

    ++log.training_steps;
    log.training_cost += result.cost;
    episode.episode_return += result.reward;
    episode.cost += result.cost;
    ++episode.length;
    if (result.terminated || result.truncated) {
      episode.terminated = result.terminated;
      episode.truncated = result.truncated;
      episode.failure = is_failure(train_env->spec(), episode.cost);
      episode.end_step = log.training_steps;
      log.training_episodes.push_back(episode);
    }
    const bool evaluation_due = log.training_steps % protocol.eval_every == 0 || log.training_steps == protocol.steps;
    if (evaluation_due) {
      run_evaluation();
    } else if (log.training_steps % kProgressInterval == 0) {
      report();
    }
  }
  return log;
}

}  // namespace safegym::harness
