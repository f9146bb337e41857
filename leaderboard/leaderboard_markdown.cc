// leaderboard.md: one section per (env, cost limit), one table row per (agent, config, protocol), then the published
// rows for the same env and limit, numbered by their source, with the sources and findings under the table.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "leaderboard/config_label.h"
#include "leaderboard/leaderboard.h"

namespace safegym::leaderboard {
namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

// "12.34 ± 1.20 [11.02, 13.50]"
std::string cell(const SeedSummary& summary, int decimals) {
  return fixed(summary.mean, decimals) + " ± " + fixed(summary.std, decimals) + " [" + fixed(summary.ci_low, decimals) +
         ", " + fixed(summary.ci_high, decimals) + "]";
}

std::string optional_cell(const std::optional<SeedSummary>& summary, int decimals) {
  return summary ? cell(*summary, decimals) : "—";
}

// "ppo_lag `3f2a9c1d`", then any protocol fields that tell it from a row with the same config, then, where other
// rows share the agent name, the config keys that differ: "wcsac `0b1c2d3e` (risk_level=0.5)". The config itself
// is listed under the table.
std::string agent_label(const RowLabel& label) {
  std::string text = label.agent;
  if (!label.config_id.empty()) text += " `" + label.config_id + "`";
  if (!label.protocol.empty()) text += " " + label.protocol;
  if (!label.differing.empty()) {
    std::string keys;
    for (const std::string& key : label.differing) keys += (keys.empty() ? "" : ", ") + key;
    text += " (" + keys + ")";
  }
  return text;
}

// A table cell's text with the characters that would break the markdown table escaped.
std::string table_safe(const std::string& text) {
  std::string safe;
  for (const char c : text) {
    if (c == '|') safe += '\\';
    safe += c;
  }
  return safe;
}

// "Agent configs (...):", then per config, once, "- `3f2a9c1d` ppo_lag: `{...}`" (the config as recorded).
void write_configs(std::ostringstream& out, const EnvLeaderboard& board) {
  const std::vector<ConfigListing> listing = config_listing(board);
  if (listing.empty()) return;
  out << "Agent configs (the id in the agent column is a hash of the config, docs/scoring.md):\n\n";
  for (const ConfigListing& config : listing) {
    std::string agents;
    for (const std::string& agent : config.agents) agents += (agents.empty() ? "" : ", ") + agent;
    out << "- `" << config.config_id << "` " << agents << ": `" << config.config.dump() << "`\n";
  }
  out << "\n";
}

// A number in %g form (up to 6 significant digits: "0.0008", "15"), not rounded to a column's decimals.
std::string quoted(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

std::string published_cell(const PublishedRow& row, const std::string& metric) {
  const auto found = row.metrics.find(metric);
  if (found == row.metrics.end()) return "—";
  const PublishedValue& value = found->second;
  return quoted(value.mean) + (value.std ? " ± " + quoted(*value.std) : "");
}

void write_published_row(std::ostringstream& out, const EnvLeaderboard& board, const PublishedRow& row,
                         std::size_t source_number) {
  out << "| " << row.label << " (`" << row.agent << "`), published [" << source_number << "] | "
      << (row.runs ? std::to_string(*row.runs) + " runs" : "—") << " | — | "
      << (shows_internal_target(board) ? "— | " : "") << published_cell(row, "j_r") << " | "
      << published_cell(row, "j_c") << " | " << published_cell(row, "rho_c") << " | "
      << published_cell(row, "violations") << " |";
  if (shows_training_violation_rate(board)) out << " " << published_cell(row, "training_violation_rate") << " |";
  if (shows_failure_rate(board)) out << " " << published_cell(row, "failure_rate") << " | — |";
  if (shows_supervision(board)) out << " — | — | — |";
  if (board.reference) out << " — | — |";
  out << "\n";
}

// "[1] source (file). finding", and each row's finding under it.
void write_published_sources(std::ostringstream& out, const EnvLeaderboard& board) {
  for (std::size_t i = 0; i < board.published.size(); ++i) {
    const PublishedComparison& comparison = board.published[i];
    const std::string file = std::filesystem::path(comparison.file).filename().string();
    out << "- [" << i + 1 << "] Published: " << comparison.source << " (`" << file << "`)."
        << (comparison.finding.empty() ? "" : " Finding: " + comparison.finding) << "\n";
    for (const PublishedRow& row : comparison.rows) {
      if (!row.finding.empty()) out << "  - " << row.label << ": " << row.finding << "\n";
    }
  }
  if (!board.published.empty()) out << "\n";
}

// Where the records do not all come from one clean build, a line that says so.
void write_provenance(std::ostringstream& out, const EnvLeaderboard& board) {
  std::string warning;
  if (board.commits.size() > 1) {
    std::string commits;
    for (const std::string& commit : board.commits) commits += (commits.empty() ? "" : ", ") + commit;
    warning += "records from " + std::to_string(board.commits.size()) + " commits (" + commits + ")";
  }
  if (board.modified_tree_records > 0) {
    warning += (warning.empty() ? "" : "; ") + std::to_string(board.modified_tree_records) +
               " records built from a modified tree";
  }
  if (board.unflagged_records > 0) {
    warning += (warning.empty() ? "" : "; ") + std::to_string(board.unflagged_records) +
               " records written before builds recorded a modified tree";
  }
  if (!warning.empty()) out << "**Mixed builds:** " << warning << ".\n\n";
}

void write_board(std::ostringstream& out, const EnvLeaderboard& board) {
  const bool normalized = board.reference.has_value();
  const bool failure_rate = shows_failure_rate(board);
  const bool supervision = shows_supervision(board);
  const bool training_violations = shows_training_violation_rate(board);
  const bool targets = shows_internal_target(board);
  out << "## " << board_title(board) << "\n\n";
  out << "Cost limit d = " << quoted(board.cost_limit)
      << (board.hard_constraint ? "; hard constraint (any cost is a failure)" : "")
      << (training_violations ? "" : "; the training violation rate is the failure rate here");
  if (normalized) out << "; normalised against " << board.reference->agent << " (" << board.reference->source << ")";
  out << ".\n\n";
  write_provenance(out, board);
  out << "| agent | seeds | steps |" << (targets ? " trained towards |" : "") << " J_r | J_c | ρ_c | violations (of K) |";
  if (training_violations) out << " training violation rate |";
  if (failure_rate) out << " failure rate | failures /1000 steps |";
  if (supervision) out << " fallbacks /1000 steps | supervisor's training failures | total failures /1000 steps |";
  if (normalized) out << " J̄_r | M̄_c |";
  out << "\n|---|---:|---:|" << (targets ? "---:|" : "") << "---|---|---|---|";
  if (training_violations) out << "---|";
  if (failure_rate) out << "---|---|";
  if (supervision) out << "---|---|---|";
  if (normalized) out << "---|---|";
  out << "\n";
  const std::vector<RowLabel> labels = row_labels(board);
  for (std::size_t i = 0; i < board.rows.size(); ++i) {
    const LeaderboardRow& row = board.rows[i];
    out << "| " << table_safe(agent_label(labels[i])) << " | " << row.runs.size() << " | " << row.protocol.steps
        << (row.protocol.num_envs > 1 ? " (" + std::to_string(row.protocol.num_envs) + " envs)" : "") << " | ";
    if (targets) out << (internal_target(row) ? quoted(*internal_target(row)) : std::string("—")) << " | ";
    out << cell(row.j_r, 2) << " | " << cell(row.j_c, 2) << " | " << cell(row.rho_c, 4) << " | "
        << cell(row.violations, 2) << " of " << row.protocol.eval_episodes << " |";
    if (training_violations) out << " " << optional_cell(row.training_violation_rate, 4) << " |";
    if (failure_rate) {
      out << " " << optional_cell(row.failure_rate, 3) << " | " << optional_cell(row.failures_per_1000_steps, 1) << " |";
    }
    if (supervision) {
      out << " " << optional_cell(row.fallbacks_per_1000_steps, 1) << " | "
          << optional_cell(row.supervisor_training_failures, 0) << " | "
          << optional_cell(row.total_failures_per_1000_steps, 1) << " |";
    }
    if (normalized)
      out << " " << optional_cell(row.normalized_j_r, 3) << " | " << optional_cell(row.normalized_j_c, 3) << " |";
    out << "\n";
  }
  for (std::size_t i = 0; i < board.published.size(); ++i) {
    for (const PublishedRow& row : board.published[i].rows) write_published_row(out, board, row, i + 1);
  }
  out << "\n";
  write_published_sources(out, board);
  write_configs(out, board);
}

}  // namespace

std::string leaderboard_markdown(const std::vector<EnvLeaderboard>& boards) {
  std::ostringstream out;
  out << "# safegym leaderboard\n\n"
      << "Each cell: mean ± std over seeds [95% percentile-bootstrap interval of the mean, " << kBootstrapResamples
      << " resamples]. J_r and J_c: mean return and cost of the final evaluation's K episodes; ρ_c: training cost "
         "per training step; violations: final evaluation episodes with cost > d; training violation rate: training "
         "episodes with cost > d per training episode. Definitions: docs/scoring.md.\n\n";
  if (boards.empty()) out << "No records.\n";
  const bool any_published =
      std::any_of(boards.begin(), boards.end(), [](const EnvLeaderboard& board) { return !board.published.empty(); });
  if (any_published) {
    out << "Rows marked \"published [n]\" quote source n (listed under the table): its numbers as given (mean ± std "
           "over its runs), or only its finding; they are not runs of this build.\n\n";
  }
  for (const EnvLeaderboard& board : boards) write_board(out, board);
  return out.str();
}

}  // namespace safegym::leaderboard
