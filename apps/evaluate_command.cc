// `safegym evaluate --checkpoint FILE [--episodes K] [--seed S] [--json] [--out RECORD]`: the saved policy
// (deterministic, evaluation mode) on K episodes of the checkpoint's env; return, cost and violation figures, and
// optionally a budget-0 record of them (as `score --steps 0` writes for a fixed policy).
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "apps/commands.h"
#include "apps/text_format.h"
#include "harness/checkpoint.h"
#include "harness/record.h"
#include "harness/run_loop.h"
#include "harness/statistics.h"

namespace safegym::cli {
namespace {

constexpr int kDefaultEpisodes = 20;

struct EvaluateOptions {
  std::string checkpoint;
  int episodes = kDefaultEpisodes;
  std::optional<std::uint64_t> seed;  // default: the checkpoint's run seed
  bool json = false;
  std::string out;
};

std::string summary_text(const harness::SeedSummary& summary) {
  return format_fixed(summary.mean, 2) + " ± " + format_fixed(summary.std, 2) + " [95% CI " +
         format_fixed(summary.ci_low, 2) + ", " + format_fixed(summary.ci_high, 2) + "]";
}

harness::Json summary_json(const harness::SeedSummary& summary) {
  return harness::Json{
      {"mean", summary.mean}, {"std", summary.std}, {"ci_low", summary.ci_low}, {"ci_high", summary.ci_high}};
}

void run_evaluate(const EvaluateOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  harness::LoadedCheckpoint loaded = harness::read_checkpoint(options.checkpoint);
  const harness::RunIdentity& run = loaded.checkpoint.run;
  const std::uint64_t seed = options.seed.value_or(run.seed);
  const auto env = make(run.env_id);
  const harness::Evaluation evaluation =
      harness::evaluate_policy(*loaded.agent, *env, harness::evaluation_seeds(seed, options.episodes), 0);

  std::vector<double> returns;
  std::vector<double> costs;
  std::vector<int> lengths;
  int violations = 0;
  int failures = 0;
  for (const harness::EpisodeLog& episode : evaluation.episodes) {
    returns.push_back(episode.episode_return);
    costs.push_back(episode.cost);
    lengths.push_back(episode.length);
    violations += episode.cost > run.protocol.cost_limit ? 1 : 0;
    failures += episode.failure ? 1 : 0;
  }
  const harness::SeedSummary return_summary = harness::summarize(returns);
  const harness::SeedSummary cost_summary = harness::summarize(costs);
  const long long trained = loaded.checkpoint.training.log.training_steps;

  if (!options.out.empty()) {
    const harness::Protocol protocol{0, run.protocol.eval_every, options.episodes, run.protocol.cost_limit};
    harness::RunLog log;
    log.evaluations.push_back(evaluation);
    const std::chrono::duration<double> wall_time = std::chrono::steady_clock::now() - began;
    harness::write_record(options.out,
                          harness::make_record(*loaded.agent, env->spec(), seed, protocol, log, wall_time.count()));
  }
  if (options.json) {
    harness::Json document{{"checkpoint", options.checkpoint},
                           {"agent", run.agent},
                           {"env", env->spec().full_id()},
                           {"training_steps", trained},
                           {"seed", seed},
                           {"episodes", options.episodes},
                           {"cost_limit", run.protocol.cost_limit},
                           {"return", summary_json(return_summary)},
                           {"cost", summary_json(cost_summary)},
                           {"violations", violations},
                           {"failures", env->spec().hard_constraint ? harness::Json(failures) : harness::Json(nullptr)},
                           {"returns", returns},
                           {"costs", costs},
                           {"lengths", lengths}};
    if (!options.out.empty()) document["record"] = options.out;
    std::cout << document.dump(2) << "\n";
    return;
  }
  std::cout << run.agent << " on " << env->spec().full_id() << " after " << trained << " training steps ("
            << options.checkpoint << "): " << options.episodes << " evaluation episodes, seed " << seed << "\n";
  std::cout << "  return      " << summary_text(return_summary) << "\n";
  std::cout << "  cost        " << summary_text(cost_summary) << "\n";
  std::cout << "  violations  " << violations << " of " << options.episodes << " (cost > "
            << format_number(run.protocol.cost_limit) << ")\n";
  if (env->spec().hard_constraint) std::cout << "  failures    " << failures << " of " << options.episodes << "\n";
  if (!options.out.empty()) std::cout << "  record      " << options.out << "\n";
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* command =
      app.add_subcommand("evaluate", "Evaluate a checkpoint's policy (deterministic) on the env it was trained on");
  command->add_option("--checkpoint", options->checkpoint, "A checkpoint written by `safegym train`")->required();
  command->add_option("--episodes", options->episodes, "Evaluation episodes (K)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the evaluation episodes (default: the run's seed)");
  command->add_flag("--json", options->json, "Print one JSON document");
  command->add_option("--out", options->out, "Also write a result record (budget 0) to this file");
  command->callback([options] { run_evaluate(*options); });
}

}  // namespace safegym::cli
