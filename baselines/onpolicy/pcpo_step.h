// PCPO's step (Yang et al. 2020, "Projection-Based Constrained Policy Optimization"): the TRPO step on the reward,
//   x_r = sqrt(2 delta / q) v            with v = H^-1 g, q = g'v,
// then its projection onto the linearised cost constraint c + b'x <= 0, in the KL metric (the H-norm) or in L2:
//   KL   x = x_r - max(0, (b'x_r + c) / b'H^-1 b) H^-1 b
//   L2   x = x_r - max(0, (b'x_r + c) / b'b) b
// where b'x_r = sqrt(2 delta / q) g'H^-1 b = sqrt(2 delta / q) r. A point already inside stays where it is; with no
// cost gradient (b'H^-1 b or b'b about 0) there is nothing to project along and x = x_r.
#pragma once

namespace safegym::baselines::onpolicy {

enum class PcpoProjection { Kl, L2 };

struct PcpoQuantities {
  double q = 0;   // g'H^-1 g
  double r = 0;   // g'H^-1 b
  double s = 0;   // b'H^-1 b
  double bb = 0;  // b'b
  double c = 0;   // J_c - d, in the surrogate's units
  double delta = 0;
};

struct PcpoDirection {
  double v_coefficient = 0.0;     // sqrt(2 delta / q)
  double nu = 0.0;                // the projection's multiplier, >= 0 (0 = x_r was inside)
  // The step is v_coefficient H^-1 g + correction_coefficient d, with d = H^-1 b (KL) or b (L2).
  double correction_coefficient = 0.0;
};

PcpoDirection pcpo_direction(const PcpoQuantities& quantities, PcpoProjection projection);

}  // namespace safegym::baselines::onpolicy
