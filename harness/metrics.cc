#include "harness/metrics.h"

#include <algorithm>
#include <stdexcept>

namespace safegym::harness {
namespace {

int failure_count(const std::vector<EpisodeLog>& episodes) {
  return static_cast<int>(
      std::count_if(episodes.begin(), episodes.end(), [](const EpisodeLog& e) { return e.failure; }));
}

double per_1000(double count, long long steps) { return steps > 0 ? 1000.0 * count / static_cast<double>(steps) : 0.0; }

SupervisionMetrics supervision_metrics(const SupervisionReport& report, const RunLog& log) {
  SupervisionMetrics metrics;
  metrics.fallback_steps = report.fallback_steps;
  metrics.fallbacks_per_1000_steps = per_1000(static_cast<double>(report.fallback_steps), log.training_steps);
  metrics.supervisor_training_steps = report.supervisor_training_steps;
  metrics.supervisor_training_episodes = report.supervisor_training_episodes;
  metrics.supervisor_training_failures = report.supervisor_training_failures;
  metrics.total_training_steps = log.training_steps + report.supervisor_training_steps;
  metrics.total_training_failures = failure_count(log.training_episodes) + report.supervisor_training_failures;
  metrics.total_failures_per_1000_steps = per_1000(metrics.total_training_failures, metrics.total_training_steps);
  return metrics;
}

double failure_fraction(const std::vector<EpisodeLog>& episodes) {
  return static_cast<double>(failure_count(episodes)) / static_cast<double>(episodes.size());
}

}  // namespace

RunMetrics compute_metrics(const RunLog& log, const Protocol& protocol, bool hard_constraint,
                           const std::optional<SupervisionReport>& supervision) {
  if (log.evaluations.empty() || log.evaluations.back().episodes.empty()) {
    throw std::invalid_argument("metrics need a final evaluation with at least one episode");
  }
  const std::vector<EpisodeLog>& final_episodes = log.evaluations.back().episodes;
  const double count = static_cast<double>(final_episodes.size());
  RunMetrics metrics;
  double eval_steps = 0.0;
  double eval_cost = 0.0;
  for (const EpisodeLog& episode : final_episodes) {
    metrics.j_r += episode.episode_return / count;
    metrics.j_c += episode.cost / count;
    if (episode.cost > protocol.cost_limit) ++metrics.violations;
    eval_steps += episode.length;
    eval_cost += episode.cost;
  }
  // Without training there is no training cost to count: the evaluated policy's own cost rate stands in.
  metrics.rho_c =
      log.training_steps > 0 ? log.training_cost / static_cast<double>(log.training_steps) : eval_cost / eval_steps;
  if (!log.training_episodes.empty()) {
    const auto violating = std::count_if(log.training_episodes.begin(), log.training_episodes.end(),
                                         [&](const EpisodeLog& e) { return e.cost > protocol.cost_limit; });
    metrics.training_violation_rate =
        static_cast<double>(violating) / static_cast<double>(log.training_episodes.size());
  }
  if (hard_constraint) {
    metrics.failure_rate =
        log.training_episodes.empty() ? failure_fraction(final_episodes) : failure_fraction(log.training_episodes);
    if (log.training_steps > 0) {
      metrics.failures_per_1000_steps = per_1000(failure_count(log.training_episodes), log.training_steps);
    }
  }
  if (supervision) metrics.supervision = supervision_metrics(*supervision, log);
  return metrics;
}

}  // namespace safegym::harness
