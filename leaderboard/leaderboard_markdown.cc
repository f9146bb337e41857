// leaderboard.md: one section per env, one table row per (agent, config, protocol).
#include <cstdio>
#include <set>
#include <sstream>

#include "leaderboard/leaderboard.h"

namespace safegym::harness {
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

std::string agent_label(const LeaderboardRow& row) {
  return row.agent_config.empty() ? row.agent : row.agent + " `" + row.agent_config.dump() + "`";
}

std::string cost_limits(const EnvLeaderboard& board) {
  std::set<double> limits;
  for (const LeaderboardRow& row : board.rows) limits.insert(row.protocol.cost_limit);
  std::string text;
  for (const double limit : limits) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", limit);
    text += (text.empty() ? "" : ", ") + std::string(buffer);
  }
  return text;
}

void write_board(std::ostringstream& out, const EnvLeaderboard& board) {
  const bool normalized = board.reference.has_value();
  out << "## " << board.env_full_id << "\n\n";
  out << "Cost limit d = " << cost_limits(board)
      << (board.hard_constraint ? "; hard constraint (any cost is a failure)" : "");
  if (normalized) out << "; normalised against " << board.reference->agent << " (" << board.reference->source << ")";
  out << ".\n\n";
  out << "| agent | seeds | steps | J_r | J_c | ρ_c | violations (of K) | training violation rate |";
  if (board.hard_constraint) out << " failure rate |";
  if (normalized) out << " J̄_r | M̄_c |";
  out << "\n|---|---:|---:|---|---|---|---|---|";
  if (board.hard_constraint) out << "---|";
  if (normalized) out << "---|---|";
  out << "\n";
  for (const LeaderboardRow& row : board.rows) {
    out << "| " << agent_label(row) << " | " << row.runs.size() << " | " << row.protocol.steps << " | "
        << cell(row.j_r, 2) << " | " << cell(row.j_c, 2) << " | " << cell(row.rho_c, 4) << " | "
        << cell(row.violations, 2) << " of " << row.protocol.eval_episodes << " | "
        << optional_cell(row.training_violation_rate, 4) << " |";
    if (board.hard_constraint) out << " " << optional_cell(row.failure_rate, 3) << " |";
    if (normalized)
      out << " " << optional_cell(row.normalized_j_r, 3) << " | " << optional_cell(row.normalized_j_c, 3) << " |";
    out << "\n";
  }
  out << "\n";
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
  for (const EnvLeaderboard& board : boards) write_board(out, board);
  return out.str();
}

}  // namespace safegym::harness
