#include "apps/protocol_options.h"

#include <limits>

#include <safegym/safegym.h>

#include "apps/commands.h"
#include "apps/text_format.h"

namespace safegym::cli {

void add_execution_options(CLI::App& command, int& num_envs, int& threads) {
  command.add_option("--num-envs", num_envs,
                     "Training envs stepped as one batch; steps and --eval-every must be multiples of it (results "
                     "depend on it)")
      ->check(CLI::Range(1, 1 << 16))
      ->capture_default_str();
  command.add_option("--threads", threads,
                     "Threads for stepping the envs and for the agent's updates (results do not depend on it)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

void add_protocol_options(CLI::App& command, ProtocolOptions& options) {
  command.add_option("--seeds", options.seeds, "Seeds: a range 0-4, a list 0,2,5, or both")->capture_default_str();
  command.add_option("--steps", options.steps, "Training budget in env steps per run (0: evaluate only)")
      ->check(CLI::Range(0LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  command.add_option("--eval-every", options.eval_every, "Training steps between evaluations")
      ->check(CLI::Range(1LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  command.add_option("--eval-episodes", options.eval_episodes, "Episodes per evaluation (K)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  command.add_option("--cost-limit", options.cost_limit, "Cost limit d (default: the env's spec)")
      ->check(CLI::Range(0.0, std::numeric_limits<double>::max()));
  add_execution_options(command, options.num_envs, options.threads);
  command.add_option("--agent-config", options.agent_config, "Agent settings as a JSON object")->capture_default_str();
  command.add_option("--out", options.out, "Results directory: <out>/<agent>/<env>/seed<N>.json")
      ->capture_default_str();
}

harness::Protocol resolve_protocol(const ProtocolOptions& options, const std::string& env_id) {
  const double cost_limit = options.cost_limit ? *options.cost_limit : make(env_id)->spec().cost_limit;
  return harness::Protocol{options.steps, options.eval_every, options.eval_episodes, cost_limit, options.num_envs};
}

harness::Json parsed_agent_config(const ProtocolOptions& options) {
  const harness::Json config = harness::Json::parse(options.agent_config, nullptr, /*allow_exceptions=*/false);
  if (!config.is_object()) throw UsageError("--agent-config: expected a JSON object, got " + options.agent_config);
  return config;
}

std::vector<std::string> protocol_arguments(const ProtocolOptions& options) {
  std::vector<std::string> arguments{"--steps",        std::to_string(options.steps),
                                     "--eval-every",   std::to_string(options.eval_every),
                                     "--eval-episodes", std::to_string(options.eval_episodes),
                                     "--num-envs",     std::to_string(options.num_envs),
                                     "--threads",      std::to_string(options.threads),
                                     "--agent-config", options.agent_config,
                                     "--out",          options.out};
  if (options.cost_limit) arguments.insert(arguments.end(), {"--cost-limit", format_number(*options.cost_limit)});
  return arguments;
}

}  // namespace safegym::cli
