// Projected PPO's constraint set: the parameters whose linearised cost stays within the limit,
//   { theta : g'(theta - theta_k) + c <= 0 },
// with g the cost surrogate's gradient at theta_k and c = J_C - d (in the surrogate's units).
#pragma once

#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::onpolicy {

template <typename T>
struct LinearisedConstraint {
  nn::Vector<T> gradient;  // g
  nn::Vector<T> anchor;    // theta_k
  double slack = 0.0;      // c

  double value(const nn::Vector<T>& theta) const {
    return static_cast<double>(gradient.dot(theta - anchor)) + slack;
  }
  // The Euclidean projection of theta onto the half-space: theta itself when inside, else
  // theta - g (g'(theta - theta_k) + c) / |g|^2.
  void project(nn::Vector<T>& theta) const {
    const double violation = value(theta);
    const double norm = static_cast<double>(gradient.squaredNorm());
    if (violation > 0 && norm > 0) theta -= static_cast<T>(violation / norm) * gradient;
  }
};

}  // namespace safegym::baselines::onpolicy
