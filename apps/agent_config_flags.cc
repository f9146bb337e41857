#include "apps/agent_config_flags.h"

#include <algorithm>
#include <stdexcept>

#include "apps/commands.h"
#include "apps/text_format.h"
#include "baselines/config/agent_config.h"

namespace safegym::cli {

void add_agent_config_flags(CLI::App& command, AgentConfigFlags& flags) {
  command.add_option("--config", flags.config_file,
                     "YAML file of agent settings (keys of baselines/configs/ALGO.yaml)");
  command
      .add_option("--set", flags.assignments, "Agent setting key=value (YAML value: 3e-4, [64, 64], true); repeatable")
      ->allow_extra_args(false);
}

harness::Json resolve_agent_config(const std::string& agent, const AgentConfigFlags& flags,
                                   const harness::Json& overrides) {
  const std::vector<std::string> configured = baselines::configured_algorithms();
  if (std::find(configured.begin(), configured.end(), agent) == configured.end()) {
    if (!flags.config_file.empty() || !flags.assignments.empty()) {
      throw UsageError("--config/--set: agent '" + agent +
                       "' has no config file (configured algorithms: " + join(configured, ", ") + ")");
    }
    return overrides;
  }
  try {
    const harness::Json config = baselines::resolve_config(agent, flags.config_file, flags.assignments);
    return baselines::merge_config(agent, config, overrides);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
}

}  // namespace safegym::cli
