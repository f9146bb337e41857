// The agent interface the harness trains and evaluates. An agent sees only the core API (observations, actions,
// reward, cost, episode flags); the harness owns the loop, so every agent's cost is counted the same way.
//
// Agents act and observe on batches: row i of every array belongs to training env i of a VectorEnv (num_envs rows in
// training, any number in evaluation). One env is the batch of one row, so act() and observe() below are that case
// of the same code path, not a second one.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/episode_adapter.h"
#include "harness/state_archive.h"
#include "harness/state_stream.h"

namespace safegym::harness {

// Objects keep the order their fields are written in, so records and documents read in a fixed order.
using Json = nlohmann::ordered_json;

// Training: the agent may explore. Evaluation: its deterministic policy (a fixed agent such as `random` has no
// other policy than the one it always follows; see docs/scoring.md).
enum class ActMode { Training, Evaluation };

// One training step of num_envs envs as the agent observes it, every array row-major with a row per env. The spans
// are valid only during the observe_batch() call.
struct TransitionBatch {
  int num_envs = 0;
  std::span<const double> obs;                 // num_envs x obs_dim: what act_batch() was given
  std::span<const double> actions;             // num_envs x act_dim: what act_batch() returned
  std::span<const double> rewards;             // num_envs
  std::span<const double> costs;               // num_envs
  std::span<const std::uint8_t> terminated;    // num_envs, 0 or 1
  std::span<const std::uint8_t> truncated;     // num_envs, 0 or 1
  std::span<const double> next_obs;            // num_envs x obs_dim: after the step (the last one where it ended)

  bool episode_over(int env) const { return terminated[env] != 0 || truncated[env] != 0; }
};

// One training step of one env.
struct Transition {
  std::span<const double> obs;
  std::span<const double> action;
  double reward = 0.0;
  double cost = 0.0;
  bool terminated = false;
  bool truncated = false;
  std::span<const double> next_obs;
};

// What a supervised agent's results rest on beyond its own training log (docs/scoring.md, "Supervised agents"):
// the steps on which its safety mechanism overruled its policy, and the supervisor's own training.
struct SupervisionReport {
  // Training steps on which the policy's action was overruled: TL-SS found no candidate action judged safe,
  // Recovery RL's shield handed the step to its recovery policy.
  long long fallback_steps = 0;
  long long supervisor_training_steps = 0;  // the supervisor's own training run
  int supervisor_training_episodes = 0;     // finished ones
  int supervisor_training_failures = 0;

  bool operator==(const SupervisionReport&) const = default;
};

class Agent {
 public:
  virtual ~Agent() = default;

  // Registry name, e.g. "random"; the records' `agent.name`.
  virtual std::string name() const = 0;
  // Every setting that changes behaviour (hyperparameters); the records' `agent.config`.
  virtual Json config() const = 0;
  // The actions for `num_envs` observations (num_envs x obs_dim, row-major): num_envs x flat_size(action space)
  // doubles, row-major, valid until the next act_batch() call. In training, num_envs is the run's (AgentContext).
  virtual std::span<const double> act_batch(std::span<const double> obs, int num_envs, ActMode mode) = 0;
  // Called after every training step of the batch the last training act_batch() acted for (never in evaluation).
  virtual void observe_batch(const TransitionBatch& batch) = 0;
  // The agent's whole state, one list for both directions (harness/state_archive.h): what it learned and, for a
  // learning agent, everything its training continues from (optimizer moments, generators, partly filled buffers),
  // so that a loaded agent evaluates identically and a resumed run equals an uninterrupted one. The harness wraps
  // this in a checkpoint file that also names the agent and its config; it loads into an agent built from that
  // same name and config.
  virtual void serialize(StateArchive& archive) = 0;
  void save(StateWriter& out) const { save_state(out, *this); }
  void load(StateReader& in) { load_state(in, *this); }
  // Supervised agents (TL-SS, Recovery RL) only: what the record reports beside the metrics. None for the others.
  virtual std::optional<SupervisionReport> supervision() const { return std::nullopt; }
  // Agents that see the task through an adapter (harness/episode_adapter.h: Saute, early termination) return a fresh
  // one with `slots` slots; the harness makes one for the training envs and one per evaluation. None by default.
  virtual std::unique_ptr<EpisodeAdapter> make_episode_adapter(int /*slots*/) const { return nullptr; }

  // One env: act_batch() and observe_batch() with a batch of one row.
  std::span<const double> act(std::span<const double> obs, ActMode mode) { return act_batch(obs, 1, mode); }
  void observe(const Transition& transition);
};

}  // namespace safegym::harness
