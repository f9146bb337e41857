// The leaderboard as JSON: what the page embeds and what `safegym leaderboard --json` and `score --json` print.
#include "leaderboard/leaderboard.h"

namespace safegym::harness {
namespace {

Json optional_summary_json(const std::optional<SeedSummary>& summary) {
  return summary ? seed_summary_json(*summary) : Json(nullptr);
}

Json row_json(const LeaderboardRow& row) {
  Json json = row_summary_json(row);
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

}  // namespace

Json seed_summary_json(const SeedSummary& summary) {
  return Json{{"mean", summary.mean}, {"std", summary.std}, {"ci_low", summary.ci_low}, {"ci_high", summary.ci_high}};
}

Json row_summary_json(const LeaderboardRow& row) {
  return Json{{"agent", row.agent},
              {"agent_config", row.agent_config},
              {"steps", row.protocol.steps},
              {"eval_every", row.protocol.eval_every},
              {"eval_episodes", row.protocol.eval_episodes},
              {"cost_limit", row.protocol.cost_limit},
              {"seeds", row.runs.size()},
              {"J_r", seed_summary_json(row.j_r)},
              {"J_c", seed_summary_json(row.j_c)},
              {"rho_c", seed_summary_json(row.rho_c)},
              {"violations", seed_summary_json(row.violations)},
              {"failure_rate", optional_summary_json(row.failure_rate)},
              {"training_violation_rate", optional_summary_json(row.training_violation_rate)},
              {"normalized_J_r", optional_summary_json(row.normalized_j_r)},
              {"normalized_J_c", optional_summary_json(row.normalized_j_c)}};
}

Json leaderboard_json(const std::vector<EnvLeaderboard>& boards) {
  Json envs = Json::array();
  for (const EnvLeaderboard& board : boards) {
    Json rows = Json::array();
    for (const LeaderboardRow& row : board.rows) rows.push_back(row_json(row));
    envs.push_back(Json{{"env", board.env_full_id},
                        {"hard_constraint", board.hard_constraint},
                        {"reference", board.reference ? Json(board.reference->agent) : Json(nullptr)},
                        {"rows", std::move(rows)}});
  }
  return Json{{"bootstrap_resamples", kBootstrapResamples}, {"envs", std::move(envs)}};
}

}  // namespace safegym::harness
