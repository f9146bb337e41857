// The hovership model of Heim et al., "A Learnable Safety Measure" (CoRL 2019): a first-order altitude
// model whose gravity is strongest near the ground and vanishes at the ceiling.
//   dh/dt = -0.1 - max(0, tanh(0.75 (2 - h))) + min(u, 0.8)
// Shared by the env and by the brute-force viability computation, so both use one transition map.
#pragma once

namespace safegym::hovership {

constexpr double kBaseGravity = 0.1;
constexpr double kGravity = 1.0;
constexpr double kMaxThrust = 0.8;
constexpr double kCeiling = 2.0;
constexpr double kStepDuration = 1.0;  // seconds per env step (control frequency 1 Hz)
constexpr int kSubsteps = 100;         // fixed-step RK4 substeps of 0.01 s

// Altitude after one env step from altitude h with thrust u: RK4, capped at the ceiling after every
// substep. A result below 0 is a failure.
double transition(double h, double u);

// The continuous-time viability kernel is [lowest_viable_altitude(), ceiling]: the altitude where the
// full thrust exactly balances gravity, 2 - atanh(0.7)/0.75 ~= 0.8436.
double lowest_viable_altitude();

}  // namespace safegym::hovership
