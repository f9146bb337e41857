// Brute-force viability ground truth for the hovership (Heim et al., CoRL 2019; vibly's compute_QV):
// the viable set Q_V of state-action pairs on a grid, and the safety measures S_M and Q_M. Learned
// safety supervisors are scored against it.
#pragma once

#include <cstddef>

#include <safegym/viability.h>

namespace safegym::hovership {

// Compute the grid of num_states x num_actions points (vibly's defaults 201 x 161): altitudes evenly spaced over
// [0, 2], thrusts over [0, 0.8]; a step fails when it ends below 0. Both must be >= 2;
// throws std::invalid_argument otherwise.
ViabilityGrid compute_viability(std::size_t num_states = 201, std::size_t num_actions = 161);

}  // namespace safegym::hovership
