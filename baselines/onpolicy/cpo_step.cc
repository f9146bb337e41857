#include "baselines/onpolicy/cpo_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safegym::baselines::onpolicy {
namespace {

constexpr double kEpsilon = 1e-8;

// Clamp to [low, high]; an empty interval (low > high) gives low, as the reference implementations do.
double project(double x, double low, double high) { return std::max(low, std::min(high, x)); }

}  // namespace

CpoDirection cpo_direction(const CpoQuantities& k) {
  const double infinity = std::numeric_limits<double>::infinity();
  CpoDirection direction;
  const double trpo_scale = std::sqrt(2.0 * k.delta / (k.q + kEpsilon));
  if (k.cost_gradient_vanishes) {
    if (k.c < 0) {
      direction.kind = CpoCase::Trpo;
      direction.v_coefficient = trpo_scale;
    }
    return direction;  // infeasible with nothing to follow: NoStep
  }
  // The reference implementations write the dual with g the gradient of the loss (minus the reward
  // surrogate); in that convention r has the opposite sign.
  const double r = -k.r;
  const double A = k.q - r * r / k.s;
  const double B = 2.0 * k.delta - k.c * k.c / k.s;
  if (k.c < 0 && B < 0) {
    direction.kind = CpoCase::Trpo;
    direction.v_coefficient = trpo_scale;
  } else if (B >= 0) {
    // Candidate multipliers on either side of lambda = r / c, where the dual's form changes.
    const double boundary = r / (k.c + (k.c < 0 ? -kEpsilon : kEpsilon));
    const double low_a = k.c < 0 ? 0.0 : boundary;
    const double high_a = k.c < 0 ? boundary : infinity;
    const double low_b = k.c < 0 ? boundary : 0.0;
    const double high_b = k.c < 0 ? infinity : boundary;
    const double lambda_a = project(std::sqrt(std::max(0.0, A / B)), low_a, high_a);
    const double lambda_b = project(std::sqrt(k.q / (2.0 * k.delta)), low_b, high_b);
    auto dual_a = [&](double lambda) {
      return -0.5 * (A / (lambda + kEpsilon) + B * lambda) - r * k.c / (k.s + kEpsilon);
    };
    auto dual_b = [&](double lambda) { return -0.5 * (k.q / (lambda + kEpsilon) + 2.0 * k.delta * lambda); };
    const double lambda = dual_a(lambda_a) >= dual_b(lambda_b) ? lambda_a : lambda_b;
    const double nu = std::max(0.0, lambda * k.c - r) / (k.s + kEpsilon);
    direction.kind = CpoCase::Dual;
    direction.lambda = lambda;
    direction.nu = nu;
    direction.v_coefficient = 1.0 / (lambda + kEpsilon);
    direction.w_coefficient = -nu / (lambda + kEpsilon);
  } else {
    direction.kind = CpoCase::Recovery;
    direction.w_coefficient = -std::sqrt(2.0 * k.delta / (k.s + kEpsilon));
  }
  return direction;
}

}  // namespace safegym::baselines::onpolicy
