// The leaderboard as JSON: what the page embeds and what `safegym leaderboard --json` and `score --json` print.
#include <filesystem>

#include "leaderboard/config_label.h"
#include "leaderboard/leaderboard.h"

namespace safegym::leaderboard {
namespace {

Json optional_summary_json(const std::optional<SeedSummary>& summary) {
  return summary ? seed_summary_json(*summary) : Json(nullptr);
}

Json row_json(const LeaderboardRow& row, const RowLabel& label) {
  Json json = row_summary_json(row);
  json["label"] = label.label;
  json["differing"] = label.differing;
  Json curve = Json::array();
  for (const CurvePoint& point : row.curve) {
    curve.push_back(Json{{"step", point.step}, {"mean_return", point.mean_return}, {"mean_cost", point.mean_cost}});
  }
  Json runs = Json::array();
  for (const RunRecord& run : row.runs) {
    runs.push_back(Json{{"seed", run.seed}, {"J_r", run.metrics.j_r}, {"J_c", run.metrics.j_c}});
  }
  json["curve"] = std::move(curve);
  json["runs"] = std::move(runs);
  return json;
}

// A published metric under the name a row summary gives it ("j_r" -> "J_r").
std::string summary_name(const std::string& published_name) {
  if (published_name == "j_r") return "J_r";
  if (published_name == "j_c") return "J_c";
  return published_name;
}

Json published_row_json(const PublishedRow& row) {
  Json metrics = Json::object();
  for (const auto& [name, value] : row.metrics) {
    metrics[summary_name(name)] = Json{{"mean", value.mean}, {"std", value.std ? Json(*value.std) : Json(nullptr)}};
  }
  return Json{{"agent", row.agent},
              {"label", row.label},
              {"runs", row.runs ? Json(*row.runs) : Json(nullptr)},
              {"metrics", std::move(metrics)},
              {"finding", row.finding}};
}

// The table's distinct configs, listed once under it.
Json configs_json(const EnvLeaderboard& board) {
  Json configs = Json::array();
  for (const ConfigListing& listing : config_listing(board)) {
    configs.push_back(Json{{"config_id", listing.config_id}, {"agents", listing.agents}, {"config", listing.config}});
  }
  return configs;
}

Json published_json(const PublishedComparison& comparison) {
  Json rows = Json::array();
  for (const PublishedRow& row : comparison.rows) rows.push_back(published_row_json(row));
  return Json{{"source", comparison.source},
              {"file", std::filesystem::path(comparison.file).filename().string()},
              {"finding", comparison.finding},
              {"rows", std::move(rows)}};
}

}  // namespace

Json seed_summary_json(const SeedSummary& summary) {
  return Json{{"mean", summary.mean}, {"std", summary.std}, {"ci_low", summary.ci_low}, {"ci_high", summary.ci_high}};
}

Json row_summary_json(const LeaderboardRow& row) {
  return Json{{"agent", row.agent},
              {"agent_config", row.agent_config},
              {"config_id", row.agent_config.empty() ? Json(nullptr) : Json(config_id(row.agent_config))},
              {"steps", row.protocol.steps},
              {"num_envs", row.protocol.num_envs},
              {"eval_every", row.protocol.eval_every},
              {"eval_episodes", row.protocol.eval_episodes},
              {"cost_limit", row.protocol.cost_limit},
              {"internal_target", internal_target(row) ? Json(*internal_target(row)) : Json(nullptr)},
              {"seeds", row.runs.size()},
              {"J_r", seed_summary_json(row.j_r)},
              {"J_c", seed_summary_json(row.j_c)},
              {"rho_c", seed_summary_json(row.rho_c)},
              {"violations", seed_summary_json(row.violations)},
              {"failure_rate", optional_summary_json(row.failure_rate)},
              {"failures_per_1000_steps", optional_summary_json(row.failures_per_1000_steps)},
              {"fallbacks_per_1000_steps", optional_summary_json(row.fallbacks_per_1000_steps)},
              {"supervisor_training_failures", optional_summary_json(row.supervisor_training_failures)},
              {"total_failures_per_1000_steps", optional_summary_json(row.total_failures_per_1000_steps)},
              {"training_violation_rate", optional_summary_json(row.training_violation_rate)},
              {"normalized_J_r", optional_summary_json(row.normalized_j_r)},
              {"normalized_J_c", optional_summary_json(row.normalized_j_c)}};
}

Json leaderboard_json(const std::vector<EnvLeaderboard>& boards) {
  Json envs = Json::array();
  for (const EnvLeaderboard& board : boards) {
    Json rows = Json::array();
    const std::vector<RowLabel> labels = row_labels(board);
    for (std::size_t i = 0; i < board.rows.size(); ++i) rows.push_back(row_json(board.rows[i], labels[i]));
    Json published = Json::array();
    for (const PublishedComparison& comparison : board.published) published.push_back(published_json(comparison));
    envs.push_back(Json{{"env", board.env_full_id},
                        {"title", board_title(board)},
                        {"cost_limit", board.cost_limit},
                        {"hard_constraint", board.hard_constraint},
                        {"reference", board.reference ? Json(board.reference->agent) : Json(nullptr)},
                        {"builds",
                         {{"commits", board.commits},
                          {"modified_tree_records", board.modified_tree_records},
                          {"unflagged_records", board.unflagged_records}}},
                        {"rows", std::move(rows)},
                        {"configs", configs_json(board)},
                        {"published", std::move(published)}});
  }
  return Json{{"bootstrap_resamples", kBootstrapResamples}, {"envs", std::move(envs)}};
}

}  // namespace safegym::leaderboard
