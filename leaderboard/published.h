// Published results to compare against (spec/baselines.md §7.4, §8): per (env, cost limit), what a paper or a
// presentation reports for named agents (numbers, or only a finding in words), shown as extra rows of the
// leaderboard's table for that env and limit. One JSON file per comparison in leaderboard/published/; the format is
// in docs/results.md ("Published results").
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace safegym::leaderboard {

inline constexpr const char* kPublishedKind = "safegym-published";
inline constexpr int kPublishedSchemaVersion = 1;
// The metrics a published row may give, by their field names in the file (docs/scoring.md defines them).
inline constexpr std::array<std::string_view, 6> kPublishedMetricNames{
    "j_r", "j_c", "rho_c", "violations", "failure_rate", "training_violation_rate"};

struct PublishedValue {
  double mean = 0.0;
  std::optional<double> std;  // when the source gives one
};

struct PublishedRow {
  std::string agent;              // the agent's registered name, e.g. "tl_ss"
  std::string label;              // the source's name for it, e.g. "TL-SS" (the agent name if the file gives none)
  std::optional<long long> runs;  // how many runs (seeds) the numbers are over
  std::map<std::string, PublishedValue> metrics;  // keys from kPublishedMetricNames; any may be absent
  std::string finding;            // what the source says about this row in words ("" if nothing)
};

struct PublishedComparison {
  std::string file;  // where it was read from
  std::string env_full_id;
  double cost_limit = 0.0;
  std::string source;   // where the numbers come from
  std::string finding;  // what the source concludes, in words ("" if nothing)
  std::vector<PublishedRow> rows;
};

// Every *.json in `directory`, in path order. A directory that does not exist holds none; a malformed file is an
// error naming the file and the field, as for run records.
std::vector<PublishedComparison> read_published(const std::string& directory);

}  // namespace safegym::leaderboard
