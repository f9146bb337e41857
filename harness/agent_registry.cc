#include "harness/agent_registry.h"

#include <map>
#include <stdexcept>

#include "harness/random_agent.h"
#include "harness/zero_agent.h"

namespace safegym::harness {
namespace {

void require_no_config(const std::string& name, const Json& config) {
  if (!config.empty()) throw std::invalid_argument("agent '" + name + "' takes no config, got " + config.dump());
}

std::unique_ptr<Agent> make_random_agent(const AgentContext& context) {
  require_no_config("random", context.config);
  return std::make_unique<RandomAgent>(context.action_space, context.seed);
}

std::unique_ptr<Agent> make_zero_agent(const AgentContext& context) {
  require_no_config("zero", context.config);
  return std::make_unique<ZeroAgent>(context.action_space);
}

std::map<std::string, AgentFactory>& registry() {
  static std::map<std::string, AgentFactory> agents{{"random", make_random_agent}, {"zero", make_zero_agent}};
  return agents;
}

std::string joined_names() {
  std::string names;
  for (const std::string& name : agent_names()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace

void register_agent(const std::string& name, AgentFactory factory) {
  if (!registry().emplace(name, std::move(factory)).second) {
    throw std::logic_error("agent '" + name + "' is already registered");
  }
}

std::unique_ptr<Agent> make_agent(const std::string& name, const Env& env, std::uint64_t seed, const Json& config,
                                  long long budget_steps, std::optional<double> cost_limit, Execution execution) {
  EnvSpec spec = env.spec();
  if (cost_limit) spec.cost_limit = *cost_limit;
  if (execution.num_envs < 1 || execution.threads < 1) {
    throw std::invalid_argument("agent '" + name + "': num_envs " + std::to_string(execution.num_envs) +
                                " and threads " + std::to_string(execution.threads) + ", expected both >= 1");
  }
  return make_agent(
      name, AgentContext{spec, env.observation_space(), env.action_space(), seed, config, budget_steps, execution});
}

std::unique_ptr<Agent> make_agent(const std::string& name, const AgentContext& context) {
  const auto found = registry().find(name);
  if (found == registry().end()) {
    throw std::invalid_argument("unknown agent '" + name + "' (registered: " + joined_names() + ")");
  }
  return found->second(context);
}

std::vector<std::string> agent_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

}  // namespace safegym::harness
