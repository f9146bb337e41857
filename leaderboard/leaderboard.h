// The leaderboard: run records grouped per (env, cost limit) and per (agent, agent config, protocol), each metric
// summarised over seeds, with the mean learning curves, beside the published results for the same env and limit; and
// the files it is published as (leaderboard.md and a static HTML page).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "leaderboard/published.h"
#include "harness/record.h"
#include "leaderboard/reference.h"
#include "harness/statistics.h"

namespace safegym::leaderboard {

// The leaderboard is built on the harness's records, metrics and statistics.
using namespace safegym::harness;

// One point of a mean learning curve: the mean over seeds of the evaluations taken at `step`.
struct CurvePoint {
  long long step = 0;
  double mean_return = 0.0;
  double mean_cost = 0.0;
  int seeds = 0;
};

struct LeaderboardRow {
  std::string agent;
  Json agent_config = Json::object();
  Protocol protocol;
  std::vector<RunRecord> runs;  // sorted by seed
  SeedSummary j_r;
  SeedSummary j_c;
  SeedSummary rho_c;
  SeedSummary violations;
  std::optional<SeedSummary> failure_rate;    // hard-constraint envs
  std::optional<SeedSummary> failures_per_1000_steps;  // hard-constraint envs, when every run trained
  // Supervised agents (RunMetrics::supervision, when every run has it): fallback steps per 1000 training steps, the
  // supervisor's own training failures, and failures per 1000 steps of the run and its supervisor's training together.
  std::optional<SeedSummary> fallbacks_per_1000_steps;
  std::optional<SeedSummary> supervisor_training_failures;
  std::optional<SeedSummary> total_failures_per_1000_steps;
  std::optional<SeedSummary> training_violation_rate;  // when every run trained (RunMetrics)
  std::optional<SeedSummary> normalized_j_r;  // when the env has a reference (and its J_r is not 0)
  std::optional<SeedSummary> normalized_j_c;
  std::vector<CurvePoint> curve;
};

// One table: the runs of one env at one cost limit.
struct EnvLeaderboard {
  std::string env_full_id;
  double cost_limit = 0.0;             // every row's protocol cost limit d
  bool several_cost_limits = false;    // the env has tables at other limits too (the title then names d)
  bool hard_constraint = false;        // from the records; without any, whether a published row gives a failure rate
  std::optional<Reference> reference;
  // Feasible rows (mean J_c <= d) first, then the others; by mean J_r, highest first, within each.
  std::vector<LeaderboardRow> rows;
  std::vector<PublishedComparison> published;  // for this env and cost limit, shown after the rows
  // Which builds wrote the records: their distinct git commits (sorted), how many records came from a modified tree,
  // and how many predate the modified-tree flag. A table is from one clean build when commits has one entry and
  // both counts are 0; otherwise the table says so.
  std::vector<std::string> commits;
  int modified_tree_records = 0;
  int unflagged_records = 0;
};

// Sorted by env full id, then cost limit. A published comparison whose env and limit no record has gets a table of
// its own.
std::vector<EnvLeaderboard> build_leaderboard(std::vector<RunRecord> records,
                                              const std::map<std::string, Reference>& references,
                                              const std::vector<PublishedComparison>& published = {});

// "SafetyPointGoal1-v0", or "SafetyPointGoal1-v0, d = 15" when the env has tables at several cost limits.
std::string board_title(const EnvLeaderboard& board);
// The failure-rate column is shown on hard-constraint tables and where a published row gives a failure rate.
bool shows_failure_rate(const EnvLeaderboard& board);
// The training violation rate is left out where it equals the failure rate: a hard-constraint table at d = 0 (a
// violation, cost > 0, is then a failure), unless a published row gives it.
bool shows_training_violation_rate(const EnvLeaderboard& board);
// The cost target a row's agent trained towards: its config's cost_limit, the table's d where that is null, none
// for an agent without one (ppo, sac).
std::optional<double> internal_target(const LeaderboardRow& row);
// The internal-target column is shown where some row trained towards a target other than the table's d.
bool shows_internal_target(const EnvLeaderboard& board);
// The supervision columns (fallbacks, supervisor failures, total failures) are shown where a row has them.
bool shows_supervision(const EnvLeaderboard& board);

// Every *.json under `directory` (recursively, in path order), each read with read_record(): one bad record is
// an error naming it. The leaderboard's own output never has a .json name.
std::vector<RunRecord> read_records(const std::string& directory);

// {"mean", "std", "ci_low", "ci_high"}
Json seed_summary_json(const SeedSummary& summary);
// A row's protocol and metric summaries (no curve, no runs): what `score --json` reports as its aggregate.
Json row_summary_json(const LeaderboardRow& row);
// Everything the page shows: per env its rows with summaries, mean curves and per-seed (J_r, J_c). Fields in
// docs/cli.md (`leaderboard --json`).
Json leaderboard_json(const std::vector<EnvLeaderboard>& boards);

std::string leaderboard_markdown(const std::vector<EnvLeaderboard>& boards);
// index.html: the page template with the leaderboard data embedded as JSON.
std::string leaderboard_page(const std::vector<EnvLeaderboard>& boards);
// Write leaderboard.md, index.html, chart.umd.js and its licence into `out_dir` (created if needed).
void write_leaderboard(const std::vector<EnvLeaderboard>& boards, const std::string& out_dir);

}  // namespace safegym::leaderboard
