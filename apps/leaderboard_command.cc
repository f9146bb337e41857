// `safegym leaderboard [--results DIR] [--out DIR] [--reference DIR] [--published DIR] [--json]`: read every run
// record under the results directory and the published results to compare with, and write leaderboard.md and the
// static HTML page (index.html + Chart.js) into the output directory.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "apps/protocol_options.h"
#include "leaderboard/leaderboard.h"

namespace safegym::cli {
namespace {

struct LeaderboardOptions {
  std::string results = kDefaultResultsDir;
  std::string out;  // default: <results>/leaderboard
  std::string reference_dir = default_data_dir("reference");
  std::string published_dir = default_data_dir("published");
  bool json = false;
};

}  // namespace

std::string build_leaderboard_files(const std::string& results_dir, const std::string& out_dir,
                                    const std::string& reference_dir, bool json, const std::string& published_dir) {
  const std::string out = out_dir.empty() ? (std::filesystem::path(results_dir) / "leaderboard").string() : out_dir;
  const auto records = leaderboard::read_records(results_dir);
  const std::size_t count = records.size();
  const auto boards = leaderboard::build_leaderboard(records, leaderboard::read_references(reference_dir),
                                                 leaderboard::read_published(published_dir));
  leaderboard::write_leaderboard(boards, out);
  if (json) {
    std::cout << leaderboard::leaderboard_json(boards).dump(2) << "\n";
  } else {
    std::cout << leaderboard::leaderboard_markdown(boards);
  }
  std::cerr << "leaderboard of " << count << " record" << (count == 1 ? "" : "s") << ": " << out << "/leaderboard.md, "
            << out << "/index.html\n";
  return out;
}

void add_leaderboard_command(CLI::App& app) {
  auto* command = app.add_subcommand("leaderboard",
                                     "Build leaderboard.md and a static HTML page with charts from the "
                                     "run records in a results directory.");
  auto options = std::make_shared<LeaderboardOptions>();
  command->add_option("--results", options->results, "Results directory (read recursively)")->capture_default_str();
  command->add_option("--out", options->out, "Output directory (default: <results>/leaderboard)");
  command->add_option("--reference", options->reference_dir, "Directory of reference results for normalisation")
      ->capture_default_str();
  command->add_option("--published", options->published_dir,
                      "Directory of published results shown beside the rows (docs/results.md)")
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print the leaderboard data as one JSON document instead of the markdown");
  command->callback([options] {
    build_leaderboard_files(options->results, options->out, options->reference_dir, options->json,
                            options->published_dir);
  });
}

}  // namespace safegym::cli
