// `safegym score --agent NAME --env ID [--seeds 0-4] [--steps N] [--eval-every E] [--eval-episodes K]
// [--cost-limit D] [--config FILE] [--set k=v ...] [--out DIR] [--json]`: run the scoring protocol for each seed,
// write one record per run, and report per-seed and aggregate metrics. Runs whose record is already done are
// skipped, so an interrupted score resumes.
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "apps/agent_config_flags.h"
#include "apps/commands.h"
#include "apps/progress_line.h"
#include "apps/protocol_options.h"
#include "apps/seed_list.h"
#include "apps/text_format.h"
#include "harness/agent_registry.h"
#include "leaderboard/leaderboard.h"
#include "harness/run_store.h"

namespace safegym::cli {
namespace {

struct ScoreOptions {
  std::string agent;
  std::string env;
  ProtocolOptions protocol;
  AgentConfigFlags config;
  std::string reference_dir = default_data_dir("reference");
  bool json = false;
  bool quiet = false;
};

std::string summary_text(const harness::SeedSummary& summary, int decimals) {
  return format_fixed(summary.mean, decimals) + " ± " + format_fixed(summary.std, decimals) + " [" +
         format_fixed(summary.ci_low, decimals) + ", " + format_fixed(summary.ci_high, decimals) + "]";
}

void print_report(std::ostream& out, const leaderboard::EnvLeaderboard& board,
                  const std::vector<harness::RunOutcome>& outcomes) {
  const leaderboard::LeaderboardRow& row = board.rows.front();
  const harness::Protocol& protocol = row.protocol;
  out << row.agent << " on " << board.env_full_id << ": " << outcomes.size() << " seed"
      << (outcomes.size() == 1 ? "" : "s") << ", " << protocol.steps << " training steps, evaluation every "
      << protocol.eval_every << " steps on " << protocol.eval_episodes << " episodes, cost limit "
      << format_number(protocol.cost_limit) << "\n";
  out << std::right << std::setw(6) << "seed" << std::setw(12) << "J_r" << std::setw(12) << "J_c" << std::setw(10)
      << "rho_c" << std::setw(12) << "violations";
  if (board.hard_constraint) out << std::setw(14) << "failure rate";
  out << std::setw(9) << "wall s"
      << "  record\n";
  for (const harness::RunOutcome& outcome : outcomes) {
    const harness::RunMetrics& metrics = outcome.record.metrics;
    out << std::setw(6) << outcome.record.seed << std::setw(12) << format_fixed(metrics.j_r, 2) << std::setw(12)
        << format_fixed(metrics.j_c, 2) << std::setw(10) << format_fixed(metrics.rho_c, 4) << std::setw(12)
        << metrics.violations;
    if (board.hard_constraint) out << std::setw(14) << format_fixed(metrics.failure_rate.value_or(0.0), 3);
    out << std::setw(9) << format_fixed(outcome.record.wall_time_seconds, 2) << "  " << outcome.path
        << (outcome.status == harness::RunStatus::Done ? " (done before)" : "") << "\n";
  }
  out << "over seeds, mean ± std [95% bootstrap CI, " << harness::kBootstrapResamples << " resamples]:\n";
  out << "  J_r         " << summary_text(row.j_r, 2) << "\n";
  out << "  J_c         " << summary_text(row.j_c, 2) << "\n";
  out << "  rho_c       " << summary_text(row.rho_c, 4) << "\n";
  out << "  violations  " << summary_text(row.violations, 2) << " (of " << protocol.eval_episodes << ")\n";
  if (row.failure_rate) out << "  failure     " << summary_text(*row.failure_rate, 3) << "\n";
  if (row.normalized_j_r) out << "  J_r / ref   " << summary_text(*row.normalized_j_r, 3) << "\n";
  if (row.normalized_j_c) out << "  M_c (norm.) " << summary_text(*row.normalized_j_c, 3) << "\n";
}

harness::Json report_json(const leaderboard::EnvLeaderboard& board, const std::vector<harness::RunOutcome>& outcomes) {
  harness::Json runs = harness::Json::array();
  for (const harness::RunOutcome& outcome : outcomes) {
    runs.push_back(harness::Json{
        {"seed", outcome.record.seed},
        {"path", outcome.path},
        {"status", outcome.status == harness::RunStatus::Done ? "done" : "ran"},
        {"wall_time_seconds", outcome.record.wall_time_seconds},
        {"metrics", harness::metrics_json(outcome.record.metrics)}});
  }
  return harness::Json{{"env", board.env_full_id},
                       {"hard_constraint", board.hard_constraint},
                       {"runs", std::move(runs)},
                       {"aggregate", leaderboard::row_summary_json(board.rows.front())}};
}

void run(const ScoreOptions& options) {
  const std::vector<std::uint64_t> seeds = parse_seed_list(options.protocol.seeds);
  const harness::Json agent_config =
      resolve_agent_config(options.agent, options.config, parsed_agent_config(options.protocol));
  const harness::Protocol protocol = resolve_protocol(options.protocol, options.env);
  std::vector<harness::RunOutcome> outcomes;
  std::vector<harness::RunRecord> records;
  for (const std::uint64_t seed : seeds) {
    const harness::RunRequest request{options.agent, agent_config, options.env, seed, protocol};
    harness::RunOutcome outcome;
    {
      ProgressLine progress(options.agent + " on " + options.env + " seed " + std::to_string(seed));
      outcome = harness::score_run(request, options.protocol.out, [&](const harness::Progress& p) {
        if (!options.quiet) progress.update(p);
      }, options.protocol.threads);
    }
    if (outcome.status == harness::RunStatus::Done) {
      std::cerr << "skipping " << outcome.path << " (done)\n";
    } else {
      if (!outcome.replaced.empty()) std::cerr << "replaced " << outcome.path << ": " << outcome.replaced << "\n";
      std::cerr << "wrote " << outcome.path << " (" << format_fixed(outcome.record.wall_time_seconds, 2) << " s)\n";
    }
    records.push_back(outcome.record);
    outcomes.push_back(std::move(outcome));
  }
  const auto boards = leaderboard::build_leaderboard(std::move(records), leaderboard::read_references(options.reference_dir));
  if (options.json) {
    std::cout << report_json(boards.front(), outcomes).dump(2) << "\n";
  } else if (!options.quiet) {
    print_report(std::cout, boards.front(), outcomes);
  }
}

}  // namespace

void add_score_command(CLI::App& app) {
  auto* command = app.add_subcommand("score",
                                     "Train and evaluate an agent on an env with the scoring protocol, one "
                                     "record per seed; report J_r, J_c, rho_c, violations over seeds.");
  auto options = std::make_shared<ScoreOptions>();
  command->add_option("--agent", options->agent, "Agent name")
      ->required()
      ->check(CLI::IsMember(harness::agent_names()));
  command->add_option("--env", options->env, "Env id, optionally with parameters")->required();
  add_protocol_options(*command, options->protocol);
  add_agent_config_flags(*command, options->config);
  command->add_option("--reference", options->reference_dir, "Directory of reference results for normalisation")
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print one JSON document (per-seed and aggregate metrics)");
  command->add_flag("--quiet", options->quiet, "No progress line and no report (sweep workers)");
  command->callback([options] { run(*options); });
}

}  // namespace safegym::cli
