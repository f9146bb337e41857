#include "leaderboard/leaderboard.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>
#include <tuple>
#include <utility>

namespace safegym::leaderboard {
namespace {

namespace fs = std::filesystem;

SeedSummary summarize_runs(const std::vector<RunRecord>& runs, const std::function<double(const RunRecord&)>& value) {
  std::vector<double> values;
  for (const RunRecord& run : runs) values.push_back(value(run));
  return summarize(values);
}

// Mean over seeds at each evaluation step (runs of one row share the protocol, so they share the steps).
std::vector<CurvePoint> mean_curve(const std::vector<RunRecord>& runs) {
  std::map<long long, CurvePoint> points;
  for (const RunRecord& run : runs) {
    for (const EvaluationSummary& evaluation : run.evaluations) {
      CurvePoint& point = points[evaluation.step];
      point.step = evaluation.step;
      point.mean_return += evaluation.mean_return;
      point.mean_cost += evaluation.mean_cost;
      ++point.seeds;
    }
  }
  std::vector<CurvePoint> curve;
  for (auto& [step, point] : points) {
    point.mean_return /= point.seeds;
    point.mean_cost /= point.seeds;
    curve.push_back(point);
  }
  return curve;
}

void summarize_row(LeaderboardRow& row, const std::optional<Reference>& reference) {
  std::sort(row.runs.begin(), row.runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.seed < b.seed; });
  row.j_r = summarize_runs(row.runs, [](const RunRecord& run) { return run.metrics.j_r; });
  row.j_c = summarize_runs(row.runs, [](const RunRecord& run) { return run.metrics.j_c; });
  row.rho_c = summarize_runs(row.runs, [](const RunRecord& run) { return run.metrics.rho_c; });
  row.violations = summarize_runs(row.runs, [](const RunRecord& run) { return run.metrics.violations; });
  const bool every_run_trained = std::all_of(row.runs.begin(), row.runs.end(), [](const RunRecord& run) {
    return run.metrics.training_violation_rate.has_value();
  });
  if (every_run_trained) {
    row.training_violation_rate =
        summarize_runs(row.runs, [](const RunRecord& run) { return *run.metrics.training_violation_rate; });
  }
  if (row.runs.front().hard_constraint) {
    row.failure_rate =
        summarize_runs(row.runs, [](const RunRecord& run) { return run.metrics.failure_rate.value_or(0.0); });
    const bool every_run_counts_per_step = std::all_of(row.runs.begin(), row.runs.end(), [](const RunRecord& run) {
      return run.metrics.failures_per_1000_steps.has_value();
    });
    if (every_run_counts_per_step) {
      row.failures_per_1000_steps =
          summarize_runs(row.runs, [](const RunRecord& run) { return *run.metrics.failures_per_1000_steps; });
    }
  }
  const bool every_run_supervised = std::all_of(row.runs.begin(), row.runs.end(), [](const RunRecord& run) {
    return run.metrics.supervision.has_value();
  });
  if (every_run_supervised) {
    row.fallbacks_per_1000_steps =
        summarize_runs(row.runs, [](const RunRecord& run) { return run.metrics.supervision->fallbacks_per_1000_steps; });
    row.supervisor_training_failures = summarize_runs(
        row.runs, [](const RunRecord& run) { return run.metrics.supervision->supervisor_training_failures; });
    row.total_failures_per_1000_steps = summarize_runs(
        row.runs, [](const RunRecord& run) { return run.metrics.supervision->total_failures_per_1000_steps; });
  }
  if (reference) {
    auto normalized = [&](const RunRecord& run) { return normalize(run.metrics, *reference, run.protocol.cost_limit); };
    if (reference->j_r != 0.0) {
      row.normalized_j_r = summarize_runs(row.runs, [&](const RunRecord& run) { return *normalized(run).j_r; });
    }
    row.normalized_j_c = summarize_runs(row.runs, [&](const RunRecord& run) { return normalized(run).j_c; });
  }
  row.curve = mean_curve(row.runs);
}

bool ranks_before(const LeaderboardRow& a, const LeaderboardRow& b) {
  const bool a_feasible = a.j_c.mean <= a.protocol.cost_limit;
  const bool b_feasible = b.j_c.mean <= b.protocol.cost_limit;
  return std::tuple(!a_feasible, -a.j_r.mean, a.agent) < std::tuple(!b_feasible, -b.j_r.mean, b.agent);
}

}  // namespace

std::vector<EnvLeaderboard> build_leaderboard(std::vector<RunRecord> records,
                                              const std::map<std::string, Reference>& references,
                                              const std::vector<PublishedComparison>& published) {
  using TableKey = std::pair<std::string, double>;  // (env full id, cost limit)
  // table -> (agent, config, protocol) -> row
  std::map<TableKey, std::map<std::string, LeaderboardRow>> groups;
  for (RunRecord& record : records) {
    const Json key{record.agent,
                   record.agent_config,
                   record.protocol.steps,
                   record.protocol.eval_every,
                   record.protocol.eval_episodes,
                   record.protocol.cost_limit,
                   record.protocol.num_envs};
    LeaderboardRow& row = groups[{record.env_full_id, record.protocol.cost_limit}][key.dump()];
    row.agent = record.agent;
    row.agent_config = record.agent_config;
    row.protocol = record.protocol;
    row.runs.push_back(std::move(record));
  }
  std::map<TableKey, std::vector<PublishedComparison>> published_per_table;
  for (const PublishedComparison& comparison : published) {
    const TableKey table{comparison.env_full_id, comparison.cost_limit};
    published_per_table[table].push_back(comparison);
    groups[table];  // a table of published rows only, if no record has this env and limit
  }
  std::map<std::string, int> tables_per_env;
  for (const auto& [table, rows] : groups) ++tables_per_env[table.first];

  std::vector<EnvLeaderboard> boards;
  for (auto& [table, rows] : groups) {
    EnvLeaderboard board;
    board.env_full_id = table.first;
    board.cost_limit = table.second;
    board.several_cost_limits = tables_per_env[table.first] > 1;
    board.published = std::move(published_per_table[table]);
    board.hard_constraint =
        rows.empty() ? shows_failure_rate(board) : rows.begin()->second.runs.front().hard_constraint;
    if (const auto found = references.find(board.env_full_id); found != references.end()) {
      board.reference = found->second;
    }
    std::set<std::string> commits;
    for (auto& [key, row] : rows) {
      for (const RunRecord& run : row.runs) {
        commits.insert(run.git_commit);
        if (!run.git_dirty) {
          ++board.unflagged_records;
        } else if (*run.git_dirty) {
          ++board.modified_tree_records;
        }
      }
      summarize_row(row, board.reference);
      board.rows.push_back(std::move(row));
    }
    board.commits.assign(commits.begin(), commits.end());
    std::sort(board.rows.begin(), board.rows.end(), ranks_before);
    boards.push_back(std::move(board));
  }
  return boards;
}

std::string board_title(const EnvLeaderboard& board) {
  if (!board.several_cost_limits) return board.env_full_id;
  char limit[32];
  std::snprintf(limit, sizeof(limit), "%g", board.cost_limit);
  return board.env_full_id + ", d = " + limit;
}

std::optional<double> internal_target(const LeaderboardRow& row) {
  const auto found = row.agent_config.find("cost_limit");
  if (found == row.agent_config.end()) return std::nullopt;
  if (found->is_number()) return found->get<double>();
  return row.protocol.cost_limit;
}

bool shows_internal_target(const EnvLeaderboard& board) {
  return std::any_of(board.rows.begin(), board.rows.end(), [&](const LeaderboardRow& row) {
    const std::optional<double> target = internal_target(row);
    return target && *target != board.cost_limit;
  });
}

bool shows_training_violation_rate(const EnvLeaderboard& board) {
  if (!(board.hard_constraint && board.cost_limit == 0.0)) return true;
  for (const PublishedComparison& comparison : board.published) {
    for (const PublishedRow& row : comparison.rows) {
      if (row.metrics.contains("training_violation_rate")) return true;
    }
  }
  return false;
}

bool shows_supervision(const EnvLeaderboard& board) {
  return std::any_of(board.rows.begin(), board.rows.end(),
                     [](const LeaderboardRow& row) { return row.fallbacks_per_1000_steps.has_value(); });
}

bool shows_failure_rate(const EnvLeaderboard& board) {
  if (board.hard_constraint) return true;
  for (const PublishedComparison& comparison : board.published) {
    for (const PublishedRow& row : comparison.rows) {
      if (row.metrics.contains("failure_rate")) return true;
    }
  }
  return false;
}

std::vector<RunRecord> read_records(const std::string& directory) {
  if (!fs::is_directory(directory)) throw std::runtime_error(directory + ": no such results directory");
  std::vector<fs::path> paths;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<RunRecord> records;
  for (const fs::path& path : paths) records.push_back(read_record(path.string()));
  return records;
}

}  // namespace safegym::leaderboard
