// The Lagrange multiplier of PPO-Lagrangian: lambda >= 0 trained by Adam on the loss -lambda (J_c - d), i.e.
// gradient ascent on J_c - d, then clamped to [0, upper_bound] (OmniSafe's Lagrange).
#pragma once

#include "baselines/nn/adam.h"
#include "harness/state_archive.h"

namespace safegym::baselines::onpolicy {

class LagrangeMultiplier {
 public:
  LagrangeMultiplier(double initial, double learning_rate, double upper_bound);

  // One step with the epoch's mean episode cost; returns the new lambda.
  double update(double mean_episode_cost, double cost_limit);
  double value() const { return parameter_.values[0]; }

  void serialize(harness::StateArchive& archive);

 private:
  nn::Parameters<double> parameter_;
  nn::Adam<double> optimizer_;
  double upper_bound_;
};

}  // namespace safegym::baselines::onpolicy
