// The agent interface the harness trains and evaluates. An agent sees only the core API (observations, actions,
// reward, cost, episode flags); the harness owns the loop, so every agent's cost is counted the same way.
#pragma once

#include <span>
#include <string>

#include <nlohmann/json.hpp>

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
  // Write and read back everything learned, so a saved agent evaluates identically after load().
  virtual void save(const std::string& path) const = 0;
  virtual void load(const std::string& path) = 0;
};

}  // namespace safegym::harness
