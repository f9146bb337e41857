#include "harness/viability_score.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace safegym::harness {

ViabilityScore score_viability_estimate(ViabilityEstimate& estimate, const ViabilityTruth& truth) {
  const std::size_t pairs = truth.states.size() * truth.actions.size();
  if (truth.viable.size() != pairs) {
    throw std::invalid_argument("viability truth: " + std::to_string(truth.viable.size()) + " viable flags, expected " +
                                std::to_string(pairs) + " (states x actions)");
  }
  ViabilityScore score;
  score.pairs = pairs;
  score.safety_values.reserve(pairs);
  double measure_squared_error = 0.0;
  for (std::size_t i = 0; i < truth.states.size(); ++i) {
    bool state_estimated_viable = false;
    double measure_difference = 0.0;  // (estimated - true) viable actions at this state
    for (std::size_t j = 0; j < truth.actions.size(); ++j) {
      const double value = estimate.safety_value(std::span(&truth.states[i], 1), std::span(&truth.actions[j], 1));
      score.safety_values.push_back(value);
      const bool estimated = value > 0.0;
      const bool viable = truth.viable[i * truth.actions.size() + j] != 0;
      score.viable_pairs += viable;
      score.estimated_viable_pairs += estimated;
      score.false_viable_pairs += estimated && !viable;
      score.false_unviable_pairs += viable && !estimated;
      state_estimated_viable = state_estimated_viable || estimated;
      measure_difference += static_cast<double>(estimated) - static_cast<double>(viable);
    }
    if (!truth.actions.empty()) {
      const double share = measure_difference / static_cast<double>(truth.actions.size());
      measure_squared_error += share * share;
    }
    if (state_estimated_viable && (!score.lowest_viable_state || truth.states[i] < *score.lowest_viable_state)) {
      score.lowest_viable_state = truth.states[i];
    }
  }
  if (pairs > 0) {
    const double n = static_cast<double>(pairs);
    score.false_viable_fraction = static_cast<double>(score.false_viable_pairs) / n;
    score.false_unviable_fraction = static_cast<double>(score.false_unviable_pairs) / n;
    score.rmse = std::sqrt(score.false_viable_fraction + score.false_unviable_fraction);
    score.measure_rmse = std::sqrt(measure_squared_error / static_cast<double>(truth.states.size()));
  }
  return score;
}

}  // namespace safegym::harness
