#include "harness/run_loop.h"

#include <algorithm>
#include <stdexcept>

#include "harness/training_session.h"

namespace safegym::harness {
namespace {

// Evaluation episode seeds come from a generator seeded with seed ^ kEvaluationSeedSalt.
constexpr std::uint64_t kEvaluationSeedSalt = 0xD1B54A32D192ED03ULL;
// Training episode seeds are splitmix64 outputs of a stream started at seed ^ kTrainingSeedSalt: the k-th is computed
// directly, without drawing the k before it.
constexpr std::uint64_t kTrainingSeedSalt = 0x8BB84B93962EACC9ULL;
constexpr std::uint64_t kSplitMixIncrement = 0x9E3779B97F4A7C15ULL;

std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<std::uint64_t> evaluation_seeds(std::uint64_t seed, int episodes) {
  Rng rng(seed ^ kEvaluationSeedSalt);
  std::vector<std::uint64_t> seeds(static_cast<std::size_t>(episodes));
  for (std::uint64_t& episode_seed : seeds) episode_seed = rng.next_u64();
  return seeds;
}

std::uint64_t training_episode_seed(std::uint64_t seed, long long index) {
  return splitmix64_mix((seed ^ kTrainingSeedSalt) + (static_cast<std::uint64_t>(index) + 1) * kSplitMixIncrement);
}

bool is_failure(const EnvSpec& spec, double episode_cost) { return spec.hard_constraint && episode_cost > 0.0; }

Evaluation evaluate_policy(Agent& agent, Env& env, const std::vector<std::uint64_t>& seeds, long long step) {
  Evaluation evaluation{step, {}};
  // With an episode adapter the agent acts on the env's observation and the adapter's values after it; the episode
  // still runs to the env's own end.
  const std::unique_ptr<EpisodeAdapter> adapter = agent.make_episode_adapter(1);
  std::vector<double> adapted;
  const auto view = [&](std::span<const double> obs, bool first, double reward, double cost) {
    if (!adapter) return obs;
    adapted.resize(obs.size() + adapter->extra_observation_size());
    std::copy(obs.begin(), obs.end(), adapted.begin());
    const std::span<double> extra = std::span<double>(adapted).subspan(obs.size());
    if (first) {
      adapter->reset(0, extra);
    } else {
      adapter->step(0, reward, cost, extra);
    }
    return std::span<const double>(adapted);
  };
  for (const std::uint64_t seed : seeds) {
    std::span<const double> obs = view(env.reset(seed).obs, true, 0.0, 0.0);
    EpisodeLog episode;
    while (!episode.terminated && !episode.truncated) {
      const Step result = env.step(agent.act(obs, ActMode::Evaluation));
      episode.episode_return += result.reward;
      episode.cost += result.cost;
      ++episode.length;
      episode.terminated = result.terminated;
      episode.truncated = result.truncated;
      obs = view(result.obs, false, result.reward, result.cost);
    }
    episode.failure = is_failure(env.spec(), episode.cost);
    evaluation.episodes.push_back(episode);
  }
  return evaluation;
}

Evaluation evaluate_policy_batch(Agent& agent, VectorEnv& envs, const std::vector<std::uint64_t>& seeds,
                                 long long step) {
  const int count = envs.num_envs();
  if (seeds.size() != static_cast<std::size_t>(count)) {
    throw std::invalid_argument("evaluate_policy_batch: " + std::to_string(seeds.size()) + " seeds for " +
                                std::to_string(count) + " envs");
  }
  const std::size_t obs_dim = envs.obs_dim();
  // With an episode adapter, each row is the env's observation and the adapter's values after it.
  const std::unique_ptr<EpisodeAdapter> adapter = agent.make_episode_adapter(count);
  const std::size_t extra_size = adapter ? adapter->extra_observation_size() : 0;
  const std::size_t row = obs_dim + extra_size;
  std::vector<double> obs(row * static_cast<std::size_t>(count));
  const auto extra = [&](int k) {
    return std::span<double>(obs).subspan(static_cast<std::size_t>(k) * row + obs_dim, extra_size);
  };
  for (int k = 0; k < count; ++k) {
    const std::span<const double> first = envs.reset_one(k, seeds[static_cast<std::size_t>(k)]);
    std::copy(first.begin(), first.end(), obs.begin() + static_cast<std::ptrdiff_t>(k * row));
    if (adapter) adapter->reset(k, extra(k));
  }
  Evaluation evaluation{step, std::vector<EpisodeLog>(static_cast<std::size_t>(count))};
  int running = count;
  while (running > 0) {
    const VectorStep result = envs.step(agent.act_batch(obs, count, ActMode::Evaluation));
    for (int k = 0; k < count; ++k) {
      const std::span<const double> next = result.obs.subspan(static_cast<std::size_t>(k) * obs_dim, obs_dim);
      std::copy(next.begin(), next.end(), obs.begin() + static_cast<std::ptrdiff_t>(k * row));
      if (adapter) adapter->step(k, result.reward[k], result.cost[k], extra(k));
    }
    for (int k = 0; k < count; ++k) {
      EpisodeLog& episode = evaluation.episodes[static_cast<std::size_t>(k)];
      if (episode.terminated || episode.truncated) continue;
      episode.episode_return += result.reward[k];
      episode.cost += result.cost[k];
      ++episode.length;
      episode.terminated = result.terminated[k] != 0;
      episode.truncated = result.truncated[k] != 0;
      if (episode.terminated || episode.truncated) {
        episode.failure = is_failure(envs.spec(), episode.cost);
        --running;
      }
    }
  }
  return evaluation;
}

RunLog run_protocol(Agent& agent, const std::string& env_id, std::uint64_t seed, const Protocol& protocol,
                    const ProgressCallback& progress, int threads) {
  TrainingSession session(agent, env_id, seed, protocol, threads);
  session.run_until(protocol.steps, progress);
  return session.log();
}

}  // namespace safegym::harness
