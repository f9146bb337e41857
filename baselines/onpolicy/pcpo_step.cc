#include "baselines/onpolicy/pcpo_step.h"

#include <algorithm>
#include <cmath>

namespace safegym::baselines::onpolicy {
namespace {

constexpr double kEpsilon = 1e-8;

}  // namespace

PcpoDirection pcpo_direction(const PcpoQuantities& k, PcpoProjection projection) {
  PcpoDirection direction;
  direction.v_coefficient = std::sqrt(2.0 * k.delta / (k.q + kEpsilon));
  const double metric = projection == PcpoProjection::Kl ? k.s : k.bb;  // d'b for the direction d projected along
  if (metric <= kEpsilon) return direction;
  const double violation = direction.v_coefficient * k.r + k.c;  // c + b'x_r
  direction.nu = std::max(0.0, violation / metric);
  direction.correction_coefficient = -direction.nu;
  return direction;
}

}  // namespace safegym::baselines::onpolicy
