// The flags that `score` and `sweep` share (the scoring protocol, seeds, agent config, results directory), and their
// defaults (docs/scoring.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/run_loop.h"

namespace safegym::cli {

inline constexpr long long kDefaultSteps = 100000;
inline constexpr long long kDefaultEvalEvery = 10000;
inline constexpr int kDefaultEvalEpisodes = 20;
inline constexpr const char* kDefaultSeeds = "0-4";
inline constexpr const char* kDefaultResultsDir = "results";

struct ProtocolOptions {
  long long steps = kDefaultSteps;
  long long eval_every = kDefaultEvalEvery;
  int eval_episodes = kDefaultEvalEpisodes;
  std::optional<double> cost_limit;  // default: the env's spec
  int num_envs = 1;                  // training envs stepped as one batch (part of the protocol)
  int threads = 1;                   // for env stepping and the agent's updates (never changes a result)
  std::string seeds = kDefaultSeeds;
  std::string out = kDefaultResultsDir;
  std::string agent_config = "{}";  // JSON object
};

void add_protocol_options(CLI::App& command, ProtocolOptions& options);
// --num-envs and --threads (also `train`'s).
void add_execution_options(CLI::App& command, int& num_envs, int& threads);

// The protocol for one env: the flags, with the cost limit from the env's spec unless --cost-limit was given.
harness::Protocol resolve_protocol(const ProtocolOptions& options, const std::string& env_id);

// The --agent-config object; throws UsageError if it is not a JSON object.
harness::Json parsed_agent_config(const ProtocolOptions& options);

// The flags that reproduce `options` (without --seeds), to pass on to a `safegym score` worker process.
std::vector<std::string> protocol_arguments(const ProtocolOptions& options);

}  // namespace safegym::cli
