// One run of the scoring protocol that can stop at any training step and continue later, in this process or, from a
// checkpoint (harness/checkpoint.h), in another: run_protocol() is a session run to its end in one go.
//
// Training steps a VectorEnv of protocol.num_envs envs (on `threads` threads) and the agent acts and observes on the
// whole batch. Training episode k is the k-th to start: episodes start in the order of the vector steps, and within
// one vector step in env order, and episode k is reset with training_episode_seed(seed, k). Finished episodes are
// logged in the same order: by the vector step they end in, then by env. With one env this is the single-env loop.
// Evaluation plays its K episodes on its own envs: one after the other on one env when num_envs is 1, as one batch
// of K envs (evaluate_policy_batch) otherwise.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "harness/agent.h"
#include "harness/run_loop.h"

namespace safegym::harness {

// The training episode one env is running. The env itself cannot be saved, but it is rebuilt exactly: episode
// `index` was reset with training_episode_seed(seed, index), then stepped with `actions`.
struct EpisodeInProgress {
  long long index = 0;                 // the episode's number in the run (see above); unused while not running
  bool running = false;                // false: the env starts its next episode at the next step
  EpisodeLog log;                      // return, cost and length so far
  std::vector<double> actions;         // every action of the episode so far, one after the other
  std::vector<double> last_obs;        // the observation the agent acts on next, to check the replay against

  bool operator==(const EpisodeInProgress&) const = default;
};

// Everything of a session but the agent and the envs: what a checkpoint stores.
struct TrainingState {
  RunLog log;
  std::vector<EpisodeInProgress> episodes;  // one per training env (empty: none started yet)
  long long episodes_started = 0;           // the next episode to start gets this number

  bool operator==(const TrainingState&) const = default;
};

// Wall-clock seconds of a session's parts so far (in this process), for the progress line.
struct SessionTiming {
  double env = 0.0;         // stepping and resetting the training envs
  double acting = 0.0;      // act_batch() in training
  double observing = 0.0;   // observe_batch(): storing and every update the agent runs
  double evaluating = 0.0;  // the evaluations
};

class TrainingSession {
 public:
  // A new run: nothing done yet. `threads` steps the envs (at most num_envs of them); results never depend on it.
  TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol, int threads = 1);
  // A run continued from `state`: the unfinished episodes are replayed on fresh envs (without calling the agent).
  // Throws std::runtime_error if a replay does not reach the saved observation (another build or env version).
  TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol,
                  TrainingState state, int threads = 1);
  ~TrainingSession();

  // Train until `step` training steps are done (at most the budget), with the evaluations due on the way; the first
  // call also runs the evaluation at step 0.
  void run_until(long long step, const ProgressCallback& progress = {});
  bool finished() const;

  const RunLog& log() const { return state_.log; }
  const TrainingState& state() const { return state_; }
  const std::string& env_id() const { return env_id_; }
  std::uint64_t seed() const { return seed_; }
  const Protocol& protocol() const { return protocol_; }
  const SessionTiming& timing() const { return timing_; }

 private:
  void run_evaluation(const ProgressCallback& progress);
  void report(const ProgressCallback& progress) const;
  void start_episodes();
  void replay_episode(int env);
  void training_step(const ProgressCallback& progress);

  Agent& agent_;
  std::string env_id_;
  std::uint64_t seed_;
  Protocol protocol_;
  std::unique_ptr<VectorEnv> train_envs_;
  std::unique_ptr<Env> eval_env_;             // num_envs 1
  std::unique_ptr<VectorEnv> eval_envs_;      // num_envs > 1
  std::vector<std::uint64_t> eval_seeds_;
  TrainingState state_;
  SessionTiming timing_;
  // The agent's episode adapter (harness/episode_adapter.h), if it has one, and the agent's observation size: the
  // env's plus the adapter's extra values, which follow the env's in every row of obs_ and next_obs_.
  std::unique_ptr<EpisodeAdapter> adapter_;
  std::size_t agent_obs_dim_ = 0;
  // One vector step's batch: the observations acted on, the actions, and what the step returned (with an adapter,
  // the reward and termination the agent learns from).
  std::vector<double> obs_;
  std::vector<double> actions_;
  std::vector<double> next_obs_;
  std::vector<double> rewards_;
  std::vector<std::uint8_t> terminated_;
};

}  // namespace safegym::harness
