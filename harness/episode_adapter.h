// An agent's own view of the task, step by step, where it is not the env's: what OmniSafe's env adapters do for
// Saute RL (the remaining safety budget appended to the state, the reward replaced once it is spent) and for early
// termination (the episode ends once its cost passes the limit). An agent that has one returns it from
// Agent::make_episode_adapter(), and the harness applies it:
//   - training: the agent acts on the adapted observation and learns from the adapted reward and termination; an
//     episode the adapter ends is ended for the env too (it is reset for the next one);
//   - evaluation: the agent acts on the adapted observation, but the episode runs to the env's own end: the task
//     scored is always the env's;
//   - the run's metrics (return, cost, length of every episode) are always the env's reward and cost over the steps
//     taken.
// An adapter keeps its state per slot (a training env, or an evaluation episode) and nothing else, so the harness
// rebuilds a resumed run's state by replaying the unfinished episodes through it.
#pragma once

#include <cstddef>
#include <span>

namespace safegym::harness {

class EpisodeAdapter {
 public:
  virtual ~EpisodeAdapter() = default;

  // Values appended to every observation the agent sees.
  virtual std::size_t extra_observation_size() const = 0;
  // A new episode in `slot`: writes its first extra values.
  virtual void reset(int slot, std::span<double> extra) = 0;

  struct Outcome {
    double reward = 0.0;     // what the agent learns from for this step
    bool terminate = false;  // the adapter ends the episode here
  };
  // After a step of `slot` with the env's reward and cost: the outcome, and the next extra values into `extra`.
  virtual Outcome step(int slot, double reward, double cost, std::span<double> extra) = 0;
};

}  // namespace safegym::harness
