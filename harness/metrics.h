// The per-run metrics of the scoring protocol (spec/baselines.md §1; definitions in docs/scoring.md).
#pragma once

#include <optional>

#include "harness/run_loop.h"

namespace safegym::harness {

// A supervised agent's accounting (Agent::supervision()), with the rates the leaderboard shows.
struct SupervisionMetrics {
  long long fallback_steps = 0;
  double fallbacks_per_1000_steps = 0.0;  // per 1000 of the run's own training steps
  long long supervisor_training_steps = 0;
  int supervisor_training_episodes = 0;
  int supervisor_training_failures = 0;
  // The run and its supervisor's training together: what the supervised result cost in all.
  long long total_training_steps = 0;
  int total_training_failures = 0;
  double total_failures_per_1000_steps = 0.0;

  bool operator==(const SupervisionMetrics&) const = default;
};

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
  // Hard-constraint envs with training: failed training episodes per 1000 training steps (failure_rate is per
  // episode, and an agent with long episodes can look safe per episode while failing often per step).
  std::optional<double> failures_per_1000_steps;
  // Supervised agents only.
  std::optional<SupervisionMetrics> supervision;

  bool operator==(const RunMetrics&) const = default;
};

// Throws std::invalid_argument if the log has no evaluation.
// `supervision` is the agent's Agent::supervision(), for supervised agents.
RunMetrics compute_metrics(const RunLog& log, const Protocol& protocol, bool hard_constraint,
                           const std::optional<SupervisionReport>& supervision = std::nullopt);

}  // namespace safegym::harness
