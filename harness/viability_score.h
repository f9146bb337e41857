// How well a learned viable set matches a ground truth on a grid of (state, action) pairs: the estimate's safety
// value per pair, the RMSE between its indicator [value > 0] and the true Q_V indicator, the RMSE between the
// estimated and the true viable measure per state (the share of viable actions, Heim et al.'s S_M), the false-viable pairs
// (estimated viable, not viable: the dangerous error) and the false-unviable ones, and the learned lowest viable
// state. `safegym viability SafetyHovership-v0 --checkpoint FILE` reports it (docs/cli.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "harness/viability_estimate.h"

namespace safegym::harness {

// A ground-truth viable set on a grid of one-dimensional states (observations) and actions, e.g. the hovership's
// (hovership::compute_viability). `viable` is row-major: pair (state i, action j) at i * actions.size() + j.
struct ViabilityTruth {
  std::span<const double> states;
  std::span<const double> actions;
  std::span<const std::uint8_t> viable;
};

struct ViabilityScore {
  std::vector<double> safety_values;  // per pair, row-major as ViabilityTruth::viable
  std::size_t pairs = 0;
  std::size_t viable_pairs = 0;            // in the true Q_V
  std::size_t estimated_viable_pairs = 0;  // safety value > 0
  std::size_t false_viable_pairs = 0;      // estimated viable, not viable
  std::size_t false_unviable_pairs = 0;    // viable, estimated not viable
  double rmse = 0.0;                       // sqrt(mean over pairs of ([value > 0] - [viable])^2)
  // sqrt(mean over states of (estimated S_M(s) - true S_M(s))^2), S_M(s) the share of the grid's actions viable at s
  // (estimated: value > 0): the error of the viable measure, which the source's accuracy figure may be (docs).
  double measure_rmse = 0.0;
  double false_viable_fraction = 0.0;      // false-viable pairs / pairs
  double false_unviable_fraction = 0.0;    // false-unviable pairs / pairs
  std::optional<double> lowest_viable_state;  // the lowest grid state with an estimated-viable action, if any

  bool estimated_viable(std::size_t pair) const { return safety_values[pair] > 0.0; }
};

// Evaluate `estimate` at every grid pair (obs = [state], action = [action]). Throws std::invalid_argument if
// `viable` does not hold one entry per pair.
ViabilityScore score_viability_estimate(ViabilityEstimate& estimate, const ViabilityTruth& truth);

}  // namespace safegym::harness
