// `safegym viability ID [--grid NxM] [--checkpoint FILE] [--json] [--out FILE.json|FILE.csv]`: the viability
// ground truth an env registered (safegym/viability.h), summarised or exported; with --checkpoint, also the viable
// set a trained agent learned (harness::ViabilityEstimate) scored against it (harness::score_viability_estimate).
// It names no task: any env that registers a ground truth works.
#include <charconv>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/env_json.h"
#include "apps/text_format.h"
#include "harness/atomic_file.h"
#include "harness/checkpoint.h"
#include "harness/viability_estimate.h"
#include "harness/viability_score.h"
#include <safegym/registry.h>
#include <safegym/viability.h>

namespace safegym::cli {
namespace {

struct ViabilityOptions {
  std::string id;
  std::string grid;  // empty: the ground truth's default size
  std::string checkpoint;  // a trained agent whose learned viable set is scored
  bool json = false;
  std::string out;
};

// A checkpoint's agent, kept alive, and its learned viable set.
struct CheckpointEstimate {
  harness::LoadedCheckpoint loaded;
  harness::ViabilityEstimate* estimate = nullptr;
};

CheckpointEstimate load_estimate(const std::string& path, const GroundTruth& truth) {
  CheckpointEstimate result{harness::read_checkpoint(path), nullptr};
  const harness::RunIdentity& run = result.loaded.checkpoint.run;
  if (make(run.env_id)->spec().id != truth.env_id) {
    throw std::runtime_error("--checkpoint " + path + " is a run on " + run.env_id + "; the viability ground truth " +
                             "is for " + truth.env_id + " (any parameters)");
  }
  result.estimate = dynamic_cast<harness::ViabilityEstimate*>(result.loaded.agent.get());
  if (!result.estimate) {
    throw std::runtime_error("--checkpoint " + path + ": agent '" + run.agent +
                             "' does not estimate a viable set (the safety supervisors lss and tl_ss do)");
  }
  return result;
}

// A checkpoint's learned viable set, scored against the grid.
struct LearnedSet {
  std::string checkpoint;
  std::string agent;
  long long training_steps = 0;
  harness::ViabilityScore score;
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

std::size_t viable_pairs(const ViabilityGrid& grid) {
  std::size_t count = 0;
  for (std::uint8_t viable : grid.viable) count += viable;
  return count;
}

Json optional_json(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

Json learned_json(const LearnedSet& learned) {
  const harness::ViabilityScore& score = learned.score;
  return Json{{"checkpoint", learned.checkpoint},
              {"agent", learned.agent},
              {"training_steps", learned.training_steps},
              {"estimated_viable_pairs", score.estimated_viable_pairs},
              {"rmse", score.rmse},
              {"measure_rmse", score.measure_rmse},
              {"false_viable_pairs", score.false_viable_pairs},
              {"false_viable_fraction", score.false_viable_fraction},
              {"false_unviable_pairs", score.false_unviable_pairs},
              {"false_unviable_fraction", score.false_unviable_fraction},
              {"lowest_viable_state", optional_json(score.lowest_viable_state)}};
}

Json summary_json(const GroundTruth& truth, const ViabilityGrid& grid, const std::optional<LearnedSet>& learned,
                  const ViabilityOptions& options) {
  Json summary{{"id", truth.env_id},
               {"states", grid.states.size()},
               {"actions", grid.actions.size()},
               {"iterations", grid.iterations},
               {"viable_pairs", viable_pairs(grid)},
               {"pairs", grid.viable.size()},
               {"state_spacing", grid.states[1] - grid.states[0]},
               {"lowest_viable_state", optional_json(grid.lowest_viable_state())}};
  for (const GroundTruthFact& fact : truth.facts) summary[fact.key] = fact.value;
  if (learned) summary["learned"] = learned_json(*learned);
  if (!options.out.empty()) summary["out"] = options.out;
  return summary;
}

void print_learned(std::ostream& out, const LearnedSet& learned) {
  const harness::ViabilityScore& score = learned.score;
  const auto lowest = score.lowest_viable_state;
  out << "learned viable set of " << learned.agent << " after " << learned.training_steps << " training steps ("
      << learned.checkpoint << ")\n"
      << "  estimated viable pairs         " << score.estimated_viable_pairs << " of " << score.pairs << "\n"
      << "  RMSE of the Q_V indicator      " << format_fixed(score.rmse, 4) << "\n"
      << "  RMSE of the viable measure     " << format_fixed(score.measure_rmse, 4) << " (per state)\n"
      << "  false viable (dangerous)       " << score.false_viable_pairs << " pairs, "
      << format_fixed(score.false_viable_fraction, 4) << " of all\n"
      << "  false unviable                 " << score.false_unviable_pairs << " pairs, "
      << format_fixed(score.false_unviable_fraction, 4) << " of all\n"
      << "  lowest viable grid state       " << (lowest ? format_number(*lowest) : "none") << "\n";
}

void print_summary(std::ostream& out, const GroundTruth& truth, const ViabilityGrid& grid,
                   const std::optional<LearnedSet>& learned, const ViabilityOptions& options) {
  const auto lowest = grid.lowest_viable_state();
  out << truth.env_id << " viability ground truth on a grid of " << grid.states.size() << " states x "
      << grid.actions.size() << " actions\n"
      << "  sweeps to the fixed point      " << grid.iterations << "\n"
      << "  viable state-action pairs      " << viable_pairs(grid) << " of " << grid.viable.size() << "\n"
      << "  lowest viable grid state       " << (lowest ? format_number(*lowest) : "none") << " (grid spacing "
      << format_number(grid.states[1] - grid.states[0]) << ")\n";
  for (const GroundTruthFact& fact : truth.facts) {
    std::string label = fact.label;
    label.resize(std::max<std::size_t>(label.size() + 1, 31), ' ');
    out << "  " << label << format_number(fact.value) << "\n";
  }
  out << "  method                         " << truth.method << "\n";
  if (learned) print_learned(out, *learned);
  if (!options.out.empty()) out << "wrote " << options.out << "\n";
}

// Rows are states, columns actions.
template <typename Value>
Json matrix_json(const ViabilityGrid& grid, const std::vector<Value>& values) {
  Json rows = Json::array();
  for (std::size_t i = 0; i < grid.states.size(); ++i) {
    Json row = Json::array();
    for (std::size_t j = 0; j < grid.actions.size(); ++j) row.push_back(values[grid.index(i, j)]);
    rows.push_back(std::move(row));
  }
  return rows;
}

// With a learned set, the file adds its safety value and indicator per pair.
std::string grid_json(const GroundTruth& truth, const ViabilityGrid& grid, const std::optional<LearnedSet>& learned) {
  Json document{{"id", truth.env_id},
                      {"states", grid.states},
                      {"actions", grid.actions},
                      {"next_state", matrix_json(grid, grid.next_state)},
                      {"failed", matrix_json(grid, grid.failed)},
                      {"viable", matrix_json(grid, grid.viable)},
                      {"q_measure", matrix_json(grid, grid.q_measure)},
                      {"s_measure", grid.s_measure},
                      {"lowest_viable_state", optional_json(grid.lowest_viable_state())},
                      {"iterations", grid.iterations}};
  for (const GroundTruthFact& fact : truth.facts) document[fact.key] = fact.value;
  if (learned) {
    const harness::ViabilityScore& score = learned->score;
    std::vector<std::uint8_t> estimated_viable;
    for (std::size_t k = 0; k < score.pairs; ++k) estimated_viable.push_back(score.estimated_viable(k));
    document["safety_value"] = matrix_json(grid, score.safety_values);
    document["estimated_viable"] = matrix_json(grid, estimated_viable);
  }
  return document.dump() + "\n";
}

std::string grid_csv(const ViabilityGrid& grid, const std::optional<LearnedSet>& learned) {
  std::string csv = "state_index,action_index,state,action,next_state,failed,viable,q_measure,s_measure";
  csv += learned ? ",safety_value,estimated_viable\n" : "\n";
  for (std::size_t i = 0; i < grid.states.size(); ++i) {
    for (std::size_t j = 0; j < grid.actions.size(); ++j) {
      const std::size_t k = grid.index(i, j);
      csv += std::to_string(i) + "," + std::to_string(j) + "," + format_number(grid.states[i]) + "," +
             format_number(grid.actions[j]) + "," + format_number(grid.next_state[k]) + "," +
             std::to_string(grid.failed[k]) + "," + std::to_string(grid.viable[k]) + "," +
             format_number(grid.q_measure[k]) + "," + format_number(grid.s_measure[i]);
      if (learned) {
        csv += "," + format_number(learned->score.safety_values[k]) + "," +
               std::to_string(learned->score.estimated_viable(k));
      }
      csv += "\n";
    }
  }
  return csv;
}

// The ground truth of `id` (a registered id, with or without parameters).
const GroundTruth& ground_truth_of(const std::string& id) {
  const std::string base_id = make(id)->spec().id;  // an unknown id is make()'s error, naming the closest ones
  if (const GroundTruth* truth = find_ground_truth(base_id)) return *truth;
  std::string ids;
  for (const std::string& known : ground_truth_ids()) ids += (ids.empty() ? "" : ", ") + known;
  throw std::invalid_argument("no viability ground truth for '" + base_id + "'; ids that have one: " +
                              (ids.empty() ? "none" : ids));
}

void run(const ViabilityOptions& options) {
  const std::optional<GridSize> requested =
      options.grid.empty() ? std::nullopt : std::optional(parse_grid(options.grid));
  const auto format = options.out.empty() ? std::nullopt : std::optional(file_format(options.out));
  const GroundTruth& truth = ground_truth_of(options.id);
  const GridSize size = requested.value_or(GridSize{truth.default_states, truth.default_actions});
  std::optional<CheckpointEstimate> checkpoint;
  if (!options.checkpoint.empty()) checkpoint = load_estimate(options.checkpoint, truth);

  ViabilityGrid grid;
  try {
    grid = truth.compute(size.states, size.actions);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--grid: ") + error.what());  // the library owns the size rule
  }

  std::optional<LearnedSet> learned;
  if (checkpoint) {
    const harness::ViabilityTruth truth{grid.states, grid.actions, grid.viable};
    learned = LearnedSet{options.checkpoint, checkpoint->loaded.checkpoint.run.agent,
                         checkpoint->loaded.checkpoint.training.log.training_steps,
                         harness::score_viability_estimate(*checkpoint->estimate, truth)};
  }

  if (format) {
    harness::write_file_atomically(
        options.out, *format == FileFormat::Json ? grid_json(truth, grid, learned) : grid_csv(grid, learned));
  }
  if (options.json) {
    std::cout << summary_json(truth, grid, learned, options).dump(2) << "\n";
  } else {
    print_summary(std::cout, truth, grid, learned, options);
  }
}

}  // namespace

void add_viability_command(CLI::App& app) {
  auto* command = app.add_subcommand("viability", "Compute the viability ground truth an env provides "
                                                  "(SafetyHovership-v0's brute-force viable set) and summarise or "
                                                  "export it, or score a learned one against it (formats in "
                                                  "docs/cli.md).");
  auto options = std::make_shared<ViabilityOptions>();
  std::string ids;
  for (const std::string& id : ground_truth_ids()) ids += (ids.empty() ? "" : ", ") + id;
  command->add_option("ID", options->id, "Env id with a viability ground truth: " + ids)->required();
  command->add_option("--grid", options->grid, "Grid size STATESxACTIONS (default: the ground truth's own; "
                                               "SafetyHovership-v0: 201x161 over altitudes [0, 2] x thrusts "
                                               "[0, 0.8])")
      ->type_name("STATESxACTIONS");
  command->add_option("--checkpoint", options->checkpoint,
                      "Also score the viable set learned by this checkpoint's agent (lss, tl_ss) against the grid")
      ->type_name("FILE");
  command->add_flag("--json", options->json, "Print the summary as one JSON document");
  command->add_option("--out", options->out, "Also write the whole grid to FILE.json or FILE.csv (atomically)")
      ->type_name("FILE");
  command->callback([options] { run(*options); });
}

}  // namespace safegym::cli
