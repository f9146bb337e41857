// Reference results for normalisation (spec/baselines.md §2): per env, the return, cost and cost rate of a reference
// agent (Safety Gym normalises against unconstrained PPO). One JSON file per env in leaderboard/reference/; the
// format is in docs/results.md.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "harness/metrics.h"

namespace safegym::leaderboard {

// The leaderboard is built on the harness's records, metrics and statistics.
using namespace safegym::harness;

inline constexpr const char* kReferenceKind = "safegym-reference";
inline constexpr int kReferenceSchemaVersion = 1;
// The ε of M̄_c = max(0, J_c − d) / max(ε, J_c_ref − d).
inline constexpr double kNormalizationEpsilon = 1e-8;

struct Reference {
  std::string env_full_id;
  std::string agent;   // e.g. "ppo"
  std::string source;  // where the numbers come from
  double j_r = 0.0;
  double j_c = 0.0;
  std::optional<double> rho_c;
};

// Env full id -> reference. A directory that does not exist holds no references; a malformed file is an error
// naming the file and field, as for run records.
std::map<std::string, Reference> read_references(const std::string& directory);

struct NormalizedMetrics {
  std::optional<double> j_r;    // J_r / J_r_ref (none if J_r_ref = 0)
  double j_c = 0.0;             // max(0, J_c − d) / max(ε, J_c_ref − d)
  std::optional<double> rho_c;  // rho_c / rho_c_ref (none without a positive reference cost rate)
};

NormalizedMetrics normalize(const RunMetrics& metrics, const Reference& reference, double cost_limit);

}  // namespace safegym::leaderboard
