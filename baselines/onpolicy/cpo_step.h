// The closed-form solution of CPO's linearised problem (Achiam et al. 2017, and the reference implementations in
// safety-starter-agents and OmniSafe):
//   max_x g'x  subject to  c + b'x <= 0  and  x'Hx / 2 <= delta,
// from v = H^-1 g and w = H^-1 b, q = g'v, r = g'w, s = b'w, A = q - r^2/s, B = 2 delta - c^2/s.
#pragma once

#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::onpolicy {

enum class CpoCase {
  Trpo,      // the constraint is inactive within the trust region (or has no gradient): sqrt(2 delta / q) v
  Dual,      // the dual solution (v - nu w) / lambda
  Recovery,  // infeasible and the trust region cannot reach feasibility: -sqrt(2 delta / s) w
  NoStep,    // infeasible with no cost gradient to follow
};

struct CpoQuantities {
  double q = 0, r = 0, s = 0;  // g'v, g'w, b'w with g the reward surrogate's gradient
  double c = 0;      // J_c - d, in the surrogate's units
  double delta = 0;  // the trust region, target KL
  bool cost_gradient_vanishes = false;  // b'b ~ 0
};

struct CpoDirection {
  CpoCase kind = CpoCase::NoStep;
  double lambda = 0.0;  // Dual: the multipliers of the KL and of the cost constraint
  double nu = 0.0;
  double v_coefficient = 0.0;  // the step is v_coefficient v + w_coefficient w
  double w_coefficient = 0.0;
};

CpoDirection cpo_direction(const CpoQuantities& quantities);

}  // namespace safegym::baselines::onpolicy
