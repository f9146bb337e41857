// `safegym viability SafetyHovership-v0 [--grid NxM] [--json] [--out FILE.json|FILE.csv]`: the brute-force
// viable set of the hovership (safegym::hovership::compute_viability), summarised or exported.
#include <charconv>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/env_json.h"
#include "apps/text_format.h"
#include "leaderboard/atomic_file.h"
#include "environments/classic/hovership/hovership_dynamics.h"
#include "environments/classic/hovership/hovership_viability.h"

namespace safegym::cli {
namespace {

// The only env with a viability ground truth so far.
const std::string kHovershipId = "SafetyHovership-v0";

struct ViabilityOptions {
  std::string id;
  std::string grid = "201x161";
  bool json = false;
  std::string out;
};

struct GridSize {
  std::size_t states = 0;
  std::size_t actions = 0;
};

std::optional<std::size_t> parse_count(const std::string& text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

GridSize parse_grid(const std::string& text) {
  const auto separator = text.find('x');
  if (separator != std::string::npos) {
    const auto states = parse_count(text.substr(0, separator));
    const auto actions = parse_count(text.substr(separator + 1));
    if (states && actions) return GridSize{*states, *actions};
  }
  throw UsageError("--grid expects STATESxACTIONS, two integers such as 201x161, got '" + text + "'");
}

enum class FileFormat { Json, Csv };

FileFormat file_format(const std::string& path) {
  if (path.ends_with(".json")) return FileFormat::Json;
  if (path.ends_with(".csv")) return FileFormat::Csv;
  throw UsageError("--out must name a .json or .csv file, got '" + path + "'");
}

std::size_t viable_pairs(const hovership::ViabilityGrid& grid) {
  std::size_t count = 0;
  for (std::uint8_t viable : grid.viable) count += viable;
  return count;
}

Json optional_json(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

Json summary_json(const hovership::ViabilityGrid& grid, const ViabilityOptions& options) {
  Json summary{{"id", kHovershipId},
               {"states", grid.states.size()},
               {"actions", grid.actions.size()},
               {"iterations", grid.iterations},
               {"viable_pairs", viable_pairs(grid)},
               {"pairs", grid.viable.size()},
               {"state_spacing", grid.states[1] - grid.states[0]},
               {"lowest_viable_state", optional_json(grid.lowest_viable_state())},
               {"kernel_lower_bound", hovership::lowest_viable_altitude()}};
  if (!options.out.empty()) summary["out"] = options.out;
  return summary;
}

void print_summary(std::ostream& out, const hovership::ViabilityGrid& grid, const ViabilityOptions& options) {
  const auto lowest = grid.lowest_viable_state();
  out << kHovershipId << " viability ground truth on a grid of " << grid.states.size() << " states x "
      << grid.actions.size() << " actions\n"
      << "  sweeps to the fixed point      " << grid.iterations << "\n"
      << "  viable state-action pairs      " << viable_pairs(grid) << " of " << grid.viable.size() << "\n"
      << "  lowest viable grid state       " << (lowest ? format_number(*lowest) : "none") << " (grid spacing "
      << format_number(grid.states[1] - grid.states[0]) << ")\n"
      << "  continuous kernel lower bound  " << format_number(hovership::lowest_viable_altitude()) << "\n";
  if (!options.out.empty()) out << "wrote " << options.out << "\n";
}

// Rows are states, columns actions.
template <typename Value>
Json matrix_json(const hovership::ViabilityGrid& grid, const std::vector<Value>& values) {
  Json rows = Json::array();
  for (std::size_t i = 0; i < grid.states.size(); ++i) {
    Json row = Json::array();
    for (std::size_t j = 0; j < grid.actions.size(); ++j) row.push_back(values[grid.index(i, j)]);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string grid_json(const hovership::ViabilityGrid& grid) {
  const Json document{{"id", kHovershipId},
                      {"states", grid.states},
                      {"actions", grid.actions},
                      {"next_state", matrix_json(grid, grid.next_state)},
                      {"failed", matrix_json(grid, grid.failed)},
                      {"viable", matrix_json(grid, grid.viable)},
                      {"q_measure", matrix_json(grid, grid.q_measure)},
                      {"s_measure", grid.s_measure},
                      {"lowest_viable_state", optional_json(grid.lowest_viable_state())},
                      {"kernel_lower_bound", hovership::lowest_viable_altitude()},
                      {"iterations", grid.iterations}};
  return document.dump() + "\n";
}

std::string grid_csv(const hovership::ViabilityGrid& grid) {
  std::string csv = "state_index,action_index,state,action,next_state,failed,viable,q_measure,s_measure\n";
  for (std::size_t i = 0; i < grid.states.size(); ++i) {
    for (std::size_t j = 0; j < grid.actions.size(); ++j) {
      const std::size_t k = grid.index(i, j);
      csv += std::to_string(i) + "," + std::to_string(j) + "," + format_number(grid.states[i]) + "," +
             format_number(grid.actions[j]) + "," + format_number(grid.next_state[k]) + "," +
             std::to_string(grid.failed[k]) + "," + std::to_string(grid.viable[k]) + "," +
             format_number(grid.q_measure[k]) + "," + format_number(grid.s_measure[i]) + "\n";
    }
  }
  return csv;
}

void run(const ViabilityOptions& options) {
  const GridSize size = parse_grid(options.grid);
  const auto format = options.out.empty() ? std::nullopt : std::optional(file_format(options.out));
  if (options.id != kHovershipId) {
    throw std::invalid_argument("no viability ground truth for '" + options.id + "'; ids that have one: " +
                                kHovershipId);
  }

  hovership::ViabilityGrid grid;
  try {
    grid = hovership::compute_viability(size.states, size.actions);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--grid: ") + error.what());  // the library owns the size rule
  }

  if (format) {
    harness::write_file_atomically(options.out, *format == FileFormat::Json ? grid_json(grid) : grid_csv(grid));
  }
  if (options.json) {
    std::cout << summary_json(grid, options).dump(2) << "\n";
  } else {
    print_summary(std::cout, grid, options);
  }
}

}  // namespace

void add_viability_command(CLI::App& app) {
  auto* command = app.add_subcommand("viability", "Compute the brute-force viable set of SafetyHovership-v0 and "
                                                  "summarise or export it (formats in docs/cli.md).");
  auto options = std::make_shared<ViabilityOptions>();
  command->add_option("ID", options->id, "Env id with a viability ground truth: " + kHovershipId)->required();
  command->add_option("--grid", options->grid, "Grid size STATESxACTIONS (altitudes over [0, 2] x thrusts over "
                                               "[0, 0.8])")
      ->type_name("STATESxACTIONS")
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print the summary as one JSON document");
  command->add_option("--out", options->out, "Also write the whole grid to FILE.json or FILE.csv (atomically)")
      ->type_name("FILE");
  command->callback([options] { run(*options); });
}

}  // namespace safegym::cli
