// How a leaderboard row names its agent: the agent name and a short config id instead of the whole config JSON, the
// config keys (and protocol fields) that tell apart rows sharing an agent name, and the configs listed once under
// each table. leaderboard.md, the page's agent cells and its chart legends all use these (docs/scoring.md).
#pragma once

#include <string>
#include <vector>

#include "leaderboard/leaderboard.h"

namespace safegym::leaderboard {

// The leaderboard is built on the harness's records, metrics and statistics.
using namespace safegym::harness;

inline constexpr std::size_t kConfigIdDigits = 8;

// The config with the keys of every object sorted, written without spaces (nlohmann::json's dump(): numbers as
// it writes them, so 40.0 and 40 differ): the same for two configs exactly when they are the same JSON value,
// whatever the order of their keys.
std::string canonical_config(const Json& config);
// The first kConfigIdDigits lowercase hex digits of the 64-bit FNV-1a hash of canonical_config(config): "3f2a9c1d".
std::string config_id(const Json& config);

// A count in short form where it is 100000 or more with at most two significant digits ("1e7", "2.5e6", "3e5"),
// otherwise in full ("20000", "123456").
std::string short_count(long long value);

struct RowLabel {
  std::string agent;
  std::string config_id;  // empty when the config is {} or null (nothing to tell apart or to list)
  // Where other rows have the same agent and config: the fewest protocol fields that tell them apart, tried in the
  // order steps, envs (num_envs), eval_every, K (eval_episodes): "steps=1e7". Else empty.
  std::string protocol;
  // agent, config id and protocol joined by spaces: "ppo_lag 3f2a9c1d steps=1e7". The agent cell and the chart
  // legends show it; it is unique within its table.
  std::string label;
  // Where other rows of the table have the same agent name: "key=value" for every config key whose value is not
  // the same in all of them (in this row's key order, then keys it lacks, "key=unset"), then the protocol fields
  // that differ and are not already in `protocol`. Values are JSON, strings unquoted, cut to 24 characters.
  std::vector<std::string> differing;
};

// One per board.rows, in the same order. Two different configs of one table with the same id (a hash collision)
// are a runtime error naming both.
std::vector<RowLabel> row_labels(const EnvLeaderboard& board);

// The table's distinct non-empty configs in the order their first row appears, each with the agent names that use
// it: listed once under the table.
struct ConfigListing {
  std::string config_id;
  std::vector<std::string> agents;
  Json config;
};
std::vector<ConfigListing> config_listing(const EnvLeaderboard& board);

}  // namespace safegym::leaderboard
