// The agent interface the harness trains and evaluates. An agent sees only the core API (observations, actions,
// reward, cost, episode flags); the harness owns the loop, so every agent's cost is counted the same way.
#pragma once

#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "leaderboard/state_stream.h"

namespace safegym::harness {

// Objects keep the order their fields are written in, so records and documents read in a fixed order.
using Json = nlohmann::ordered_json;

// Training: the agent may explore. Evaluation: its deterministic policy (a fixed agent such as `random` has no
// other policy than the one it always follows; see docs/scoring.md).
enum class ActMode { Training, Evaluation };

// One training step as the agent observes it. The spans are valid only during the observe() call.
struct Transition {
  std::span<const double> obs;
  std::span<const double> action;
  double reward = 0.0;
  double cost = 0.0;
  bool terminated = false;
  bool truncated = false;
  std::span<const double> next_obs;
};

class Agent {
 public:
  virtual ~Agent() = default;

  // Registry name, e.g. "random"; the records' `agent.name`.
  virtual std::string name() const = 0;
  // Every setting that changes behaviour (hyperparameters); the records' `agent.config`.
  virtual Json config() const = 0;
  // The action for `obs`: flat_size(action space) doubles, valid until the next act() call.
  virtual std::span<const double> act(std::span<const double> obs, ActMode mode) = 0;
  // Called after every training step (never during evaluation).
  virtual void observe(const Transition& transition) = 0;
  // Write and read back the agent's whole state: what it learned and, for a learning agent, everything its training
  // continues from (optimizer moments, generators, partly filled buffers), so that a loaded agent evaluates
  // identically and a resumed run equals an uninterrupted one. The harness wraps this in a checkpoint file that
  // also names the agent and its config; load() is called on an agent built from that same name and config.
  virtual void save(StateWriter& out) const = 0;
  virtual void load(StateReader& in) = 0;
};

}  // namespace safegym::harness
