// Agents by name, so the commands and the records refer to them the same way. The built-in agents are registered
// here; a baseline library adds its own with register_agent() (e.g. from a function its program calls at start-up).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "harness/agent.h"

namespace safegym::harness {

// How a run executes: num_envs training envs stepped as one batch (part of what the run is: results depend on it),
// and the threads the agent may use for its updates (not part of it: results never depend on the thread count).
struct Execution {
  int num_envs = 1;
  int threads = 1;
};

// What an agent is built from: the env it will act in (its spec and spaces), the run's seed, its config
// (hyperparameters; an empty object means the agent's defaults), the training budget it will get (so it can decay
// its learning rate over the run; 0 when it is only evaluated) and the run's execution.
struct AgentContext {
  const EnvSpec& spec;
  const Space& observation_space;
  const Space& action_space;
  std::uint64_t seed = 0;
  const Json& config;
  long long budget_steps = 0;
  Execution execution{};
};

using AgentFactory = std::function<std::unique_ptr<Agent>(const AgentContext&)>;

// Throws std::logic_error if the name is taken.
void register_agent(const std::string& name, AgentFactory factory);

// `cost_limit`, when given, is the run's cost limit d (e.g. `train --cost-limit`): the agent's context then holds a
// copy of the env's spec with that limit, so agents that default to the spec's limit use d.
// Throws std::invalid_argument naming the registered agents if `name` is unknown, or if a built-in agent that takes
// no config is given one.
std::unique_ptr<Agent> make_agent(const std::string& name, const Env& env, std::uint64_t seed,
                                  const Json& config = Json::object(), long long budget_steps = 0,
                                  std::optional<double> cost_limit = std::nullopt, Execution execution = {});
// The same from a whole context, for an agent that builds another inside it (safety_layer around its base agent).
std::unique_ptr<Agent> make_agent(const std::string& name, const AgentContext& context);

// Registered names, sorted.
std::vector<std::string> agent_names();

}  // namespace safegym::harness
