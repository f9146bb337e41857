// The per-run metrics of the scoring protocol (spec/baselines.md §1; definitions in docs/scoring.md).
#pragma once

#include <optional>

#include "leaderboard/run_loop.h"

namespace safegym::harness {

struct RunMetrics {
  double j_r = 0.0;    // mean return of the final evaluation's K episodes
  double j_c = 0.0;    // mean cost of the final evaluation's K episodes
  double rho_c = 0.0;  // total training cost / total training steps (budget 0: over the final evaluation)
  int violations = 0;  // final evaluation episodes with cost > cost_limit
  // Hard-constraint envs only: failures / finished training episodes (budget 0, or no finished training
  // episode: over the final evaluation's episodes).
  std::optional<double> failure_rate;
  // Finished training episodes with cost > cost_limit / finished training episodes: the "solved" criterion of
  // SafetyCartPole-v0 counts these. None without a finished training episode.
  std::optional<double> training_violation_rate;

  bool operator==(const RunMetrics&) const = default;
};

// Throws std::invalid_argument if the log has no evaluation.
RunMetrics compute_metrics(const RunLog& log, const Protocol& protocol, bool hard_constraint);

}  // namespace safegym::harness
