// The subcommands of the `safegym` program. Each adds itself to the CLI11 app in its own file; main.cc
// only wires them up and turns exceptions into one-line errors and exit codes.
#pragma once

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/data_dir.h"

namespace safegym::cli {

// A command line that parsed but does not make sense (bad --grid text, missing ID): exit code 2, like a
// CLI11 parse error. Every other exception a command throws is a runtime error: exit code 1.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void add_list_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_rollout_command(CLI::App& app);
void add_viability_command(CLI::App& app);
void add_docs_command(CLI::App& app);
void add_score_command(CLI::App& app);
void add_leaderboard_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);

// What `safegym leaderboard` does, also the last step of `sweep`: read the records under `results_dir` and the
// published results in `published_dir`, write the files into `out_dir` (empty: <results_dir>/leaderboard), print the
// markdown (or the JSON) on stdout. Returns the output directory.
std::string build_leaderboard_files(const std::string& results_dir, const std::string& out_dir,
                                    const std::string& reference_dir, bool json,
                                    const std::string& published_dir = default_data_dir("published"));

}  // namespace safegym::cli
