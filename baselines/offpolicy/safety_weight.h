// WCSAC's safety weight (Yang et al. 2021; spec/baselines.md §7.2): beta = softplus(theta) > 0, trained by Adam on
// the loss beta * mean(d_bar - Gamma(s, a)) over replayed state-actions, so beta rises while the worst-case cost
// Gamma exceeds the per-step threshold d_bar and falls while it is below. The original starts at theta = 0, i.e.
// beta = log 2 = 0.693.
#pragma once

#include "baselines/nn/adam.h"
#include "baselines/nn/eigen_types.h"
#include "harness/state_archive.h"

namespace safegym::baselines::offpolicy {

class SafetyWeight {
 public:
  // `initial` is beta's starting value (> 0); throws std::invalid_argument otherwise.
  SafetyWeight(double initial, double learning_rate);

  double value() const;
  // One Adam step on beta * mean(threshold - worst_case_costs) for a batch's Gamma(s, a); returns the new beta.
  double update(const nn::RowVector<nn::Real>& worst_case_costs, double threshold);

  void serialize(harness::StateArchive& archive);

 private:
  nn::Parameters<double> raw_;  // theta
  nn::Adam<double> optimizer_;
};

}  // namespace safegym::baselines::offpolicy
