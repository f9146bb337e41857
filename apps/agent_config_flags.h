// The agent-config flags `train` and `score` share: --config FILE (YAML) and --set key=value, for the algorithms that
// have a config file (baselines/configs/); the built-in agents (random, zero) take none.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/agent.h"

namespace safegym::cli {

struct AgentConfigFlags {
  std::string config_file;
  std::vector<std::string> assignments;  // key=value
};

void add_agent_config_flags(CLI::App& command, AgentConfigFlags& flags);

// The config `agent` runs with: for a configured algorithm its defaults, the file, the assignments, then `overrides`
// (score's --agent-config object); for any other agent `overrides` as given. Throws UsageError for a bad key, value or
// assignment, or for --config/--set given to an agent without a config file; std::runtime_error for an unreadable
// or invalid file.
harness::Json resolve_agent_config(const std::string& agent, const AgentConfigFlags& flags,
                                   const harness::Json& overrides = harness::Json::object());

}  // namespace safegym::cli
