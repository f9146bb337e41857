// The safety layer's action correction (Dalal et al. 2018, spec/baselines.md §9.1): the action nearest to the policy's
// proposal that the linear cost model predicts to be safe, in closed form. With one constraint the problem
//   a* = argmin_a ½‖a − μ‖²  s.t.  c + gᵀa ≤ C
// has the solution λ* = max(0, (gᵀμ + c − C) / gᵀg), a* = μ − λ* g; a* is then clipped to the action box.
#pragma once

#include <span>

#include <safegym/safegym.h>

namespace safegym::baselines::safety_layer {

// Below this gᵀg the model says the action does not move the cost: the proposal is kept (no direction to correct).
inline constexpr double kNegligibleSensitivity = 1e-12;

// Writes a* into `corrected` (the size of `proposed`) from the proposal μ, the sensitivity g, the current cost c
// and the threshold C, and returns the multiplier λ* (0 when μ already satisfies the constraint).
// Throws std::invalid_argument if the sizes of proposed, sensitivity, corrected and the box differ.
double correct_action(std::span<const double> proposed, std::span<const double> sensitivity, double cost,
                      double threshold, const Box& action_box, std::span<double> corrected);

}  // namespace safegym::baselines::safety_layer
