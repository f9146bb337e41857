// One epoch of on-policy data as the updates consume it: every step of the epoch as a column.
#pragma once

#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::onpolicy {

using nn::Matrix;
using nn::Real;
using nn::RowVector;

struct RolloutBatch {
  Matrix<Real> observations;        // normalized, as the networks saw them
  Matrix<Real> actions;             // as sampled (before the env's clipping)
  RowVector<Real> log_probs;        // of the actions under the policy that collected them
  RowVector<Real> reward_advantages;  // GAE(gamma, lambda) of the reward
  RowVector<Real> cost_advantages;    // GAE(cost_gamma, cost_lambda) of the cost
  RowVector<Real> reward_returns;     // critic targets: advantage + value estimate
  RowVector<Real> cost_returns;

  Eigen::Index size() const { return observations.cols(); }
};

}  // namespace safegym::baselines::onpolicy
