// `safegym`: list, inspect, roll out and document the registered environments, export the hovership's
// viability ground truth, score agents (score, sweep, leaderboard), and train and evaluate them (train, evaluate).
// Errors are one line on stderr; exit code 2 for usage errors, 1 for runtime errors.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "baselines/register_baselines.h"

namespace {

constexpr int kRuntimeErrorExit = 1;
constexpr int kUsageErrorExit = 2;

// One line, whatever the message contains, so scripts can rely on `2>&1 | head -1`.
void print_error(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  std::cerr << "safegym: error: " << message << "\n";
}

// Points at the help of the subcommand being used, if one was recognised.
std::string help_hint(const CLI::App& app) {
  const auto selected = app.get_subcommands();
  const std::string command = selected.empty() ? "safegym" : "safegym " + selected.front()->get_name();
  return " (see '" + command + " --help')";
}

}  // namespace

int main(int argc, char** argv) {
  // Before the commands are added: `score --agent` lists the registered agents.
  safegym::baselines::register_baseline_agents();
  CLI::App app{"safegym: safe-RL benchmark environments (constrained MDPs: every step returns a reward and a "
               "separate safety cost).",
               "safegym"};
  app.require_subcommand(1);
  safegym::cli::add_list_command(app);
  safegym::cli::add_info_command(app);
  safegym::cli::add_rollout_command(app);
  safegym::cli::add_viability_command(app);
  safegym::cli::add_docs_command(app);
  safegym::cli::add_score_command(app);
  safegym::cli::add_leaderboard_command(app);
  safegym::cli::add_sweep_command(app);
  safegym::cli::add_bench_command(app);
  safegym::cli::add_render_command(app);
  safegym::cli::add_train_command(app);
  safegym::cli::add_evaluate_command(app);
  // After the subcommands, which would otherwise inherit it.
  app.footer(
      "Examples:\n"
      "  safegym list\n"
      "  safegym info 'SafetyHovership-v0(task=none)'\n"
      "  safegym rollout SafetyCartPole-v0 --episodes 5 --seed 7\n"
      "  safegym rollout --all\n"
      "  safegym viability SafetyHovership-v0 --out viability.csv\n"
      "  safegym docs --out docs/envs\n"
      "  safegym score --agent random --env SafetyCartPole-v0 --seeds 0-2 --steps 5000\n"
      "  safegym leaderboard --results results\n"
      "  safegym sweep --agents random,zero --envs SafetyCartPole-v0,SafetyHovership-v0 --jobs 2\n"
      "  safegym bench --ids SafetyCartPole-v0 --json\n"
      "  safegym train ppo_lag SafetyCartPole-v0 --steps 200000 --set actor_lr=1e-3\n"
      "  safegym evaluate --checkpoint runs/ppo_lag/SafetyCartPole-v0/seed0/checkpoint.sgckpt\n"
      "JSON output (--json) is one document on stdout; fields are documented in docs/cli.md.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help arrives as a "parse error" with exit code 0; CLI11 prints the help of the selected subcommand.
    if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(error);
    print_error(error.what() + help_hint(app));
    return kUsageErrorExit;
  } catch (const safegym::cli::UsageError& error) {
    print_error(error.what() + help_hint(app));
    return kUsageErrorExit;
  } catch (const std::exception& error) {
    print_error(error.what());
    return kRuntimeErrorExit;
  }
  return 0;
}
