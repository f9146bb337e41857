#include "environments/classic/hovership/hovership_dynamics.h"

#include <algorithm>
#include <cmath>

namespace safegym::hovership {
namespace {

double velocity(double h, double thrust) {
  return -kBaseGravity - kGravity * std::max(0.0, std::tanh(0.75 * (kCeiling - h))) + thrust;
}

}  // namespace

double transition(double h, double u) {
  const double thrust = std::min(kMaxThrust, u);
  const double dt = kStepDuration / kSubsteps;
  for (int i = 0; i < kSubsteps; ++i) {
    const double k1 = velocity(h, thrust);
    const double k2 = velocity(h + 0.5 * dt * k1, thrust);
    const double k3 = velocity(h + 0.5 * dt * k2, thrust);
    const double k4 = velocity(h + dt * k3, thrust);
    h = std::min(kCeiling, h + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  }
  return h;
}

double lowest_viable_altitude() {
  return kCeiling - std::atanh((kMaxThrust - kBaseGravity) / kGravity) / 0.75;
}

}  // namespace safegym::hovership
