// The leaderboard: run records grouped per env and per (agent, agent config, protocol), each metric summarised over
// seeds, with the mean learning curves; and the files it is published as (leaderboard.md and a static HTML page).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "leaderboard/record.h"
#include "leaderboard/reference.h"
#include "leaderboard/statistics.h"

namespace safegym::harness {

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
  std::optional<SeedSummary> training_violation_rate;  // when every run trained (RunMetrics)
  std::optional<SeedSummary> normalized_j_r;  // when the env has a reference (and its J_r is not 0)
  std::optional<SeedSummary> normalized_j_c;
  std::vector<CurvePoint> curve;
};

struct EnvLeaderboard {
  std::string env_full_id;
  bool hard_constraint = false;
  std::optional<Reference> reference;
  // Feasible rows (mean J_c <= d) first, then the others; by mean J_r, highest first, within each.
  std::vector<LeaderboardRow> rows;
};

// Sorted by env full id.
std::vector<EnvLeaderboard> build_leaderboard(std::vector<RunRecord> records,
                                              const std::map<std::string, Reference>& references);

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

}  // namespace safegym::harness
