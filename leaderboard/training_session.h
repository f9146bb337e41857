// One run of the scoring protocol that can stop at any training step and continue later, in this process or, from a
// checkpoint (leaderboard/checkpoint.h), in another: run_protocol() is a session run to its end in one go.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "leaderboard/agent.h"
#include "leaderboard/run_loop.h"

namespace safegym::harness {

// The training episode that is under way. The env itself cannot be saved, but it is rebuilt exactly: episode
// `index` was reset with training_episode_seed(seed, index), then stepped with `actions`.
struct EpisodeInProgress {
  long long index = 0;                 // episodes started before this one
  bool running = false;                // false: the next step starts episode `index`
  EpisodeLog log;                      // return, cost and length so far
  std::vector<double> actions;         // every action of the episode so far, one after the other
  std::vector<double> last_obs;        // the observation the agent acts on next, to check the replay against

  bool operator==(const EpisodeInProgress&) const = default;
};

// Everything of a session but the agent and the envs: what a checkpoint stores.
struct TrainingState {
  RunLog log;
  EpisodeInProgress episode;
};

class TrainingSession {
 public:
  // A new run: nothing done yet.
  TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol);
  // A run continued from `state`: the unfinished episode is replayed on a fresh env (without calling the agent).
  // Throws std::runtime_error if the replay does not reach the saved observation (another build or env version).
  TrainingSession(Agent& agent, std::string env_id, std::uint64_t seed, const Protocol& protocol,
                  TrainingState state);

  // Train until `step` training steps are done (at most the budget), with the evaluations due on the way; the first
  // call also runs the evaluation at step 0.
  void run_until(long long step, const ProgressCallback& progress = {});
  bool finished() const;

  const RunLog& log() const { return state_.log; }
  const TrainingState& state() const { return state_; }
  const std::string& env_id() const { return env_id_; }
  std::uint64_t seed() const { return seed_; }
  const Protocol& protocol() const { return protocol_; }

 private:
  void run_evaluation(const ProgressCallback& progress);
  void report(const ProgressCallback& progress) const;
  void start_episode();
  void replay_episode();
  void training_step(const ProgressCallback& progress);

  Agent& agent_;
  std::string env_id_;
  std::uint64_t seed_;
  Protocol protocol_;
  std::unique_ptr<Env> train_env_;
  std::unique_ptr<Env> eval_env_;
  std::vector<std::uint64_t> eval_seeds_;
  TrainingState state_;
};

}  // namespace safegym::harness
