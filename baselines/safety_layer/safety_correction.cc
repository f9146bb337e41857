#include "baselines/safety_layer/safety_correction.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace safegym::baselines::safety_layer {

double correct_action(std::span<const double> proposed, std::span<const double> sensitivity, double cost,
                      double threshold, const Box& action_box, std::span<double> corrected) {
  const std::size_t size = proposed.size();
  if (sensitivity.size() != size || corrected.size() != size || action_box.low.size() != size) {
    throw std::invalid_argument("safety correction: the proposed action has " + std::to_string(size) +
                                " entries, expected the same for the sensitivity (" +
                                std::to_string(sensitivity.size()) + "), the output (" +
                                std::to_string(corrected.size()) + ") and the action box (" +
                                std::to_string(action_box.low.size()) + ")");
  }
  double sensitivity_dot_proposed = 0.0;
  double sensitivity_squared_norm = 0.0;
  for (std::size_t i = 0; i < size; ++i) {
    sensitivity_dot_proposed += sensitivity[i] * proposed[i];
    sensitivity_squared_norm += sensitivity[i] * sensitivity[i];
  }
  const double multiplier = sensitivity_squared_norm < kNegligibleSensitivity
                                ? 0.0
                                : std::max(0.0, (sensitivity_dot_proposed + cost - threshold) /
                                                    sensitivity_squared_norm);
  for (std::size_t i = 0; i < size; ++i) {
    corrected[i] = std::clamp(proposed[i] - multiplier * sensitivity[i], action_box.low[i], action_box.high[i]);
  }
  return multiplier;
}

}  // namespace safegym::baselines::safety_layer
