// The PID Lagrangian of Stooke, Achiam and Abbeel (2020), per epoch with delta = J_c - d:
//   I <- max(0, I + Ki delta);  P <- EMA(delta);  D_state <- EMA(J_c);
//   D = max(0, D_state - D_state of d_delay epochs ago);  lambda = clamp(Kp P + I + Kd D, 0, penalty_max).
// (rlpyt's cppo_pid.py and OmniSafe's pid_lagrange.py, which agree.)
#pragma once

#include <deque>

#include "harness/state_archive.h"

namespace safegym::baselines::onpolicy {

struct PidSettings {
  double kp = 0.1;
  double ki = 0.01;
  double kd = 0.01;
  int d_delay = 10;
  double delta_p_ema_alpha = 0.95;
  double delta_d_ema_alpha = 0.95;
  double penalty_max = 100.0;
  double initial = 0.001;
};

class PidLagrangian {
 public:
  explicit PidLagrangian(PidSettings settings);

  double update(double mean_episode_cost, double cost_limit);
  double value() const { return lambda_; }

  void serialize(harness::StateArchive& archive);

 private:
  PidSettings settings_;
  double lambda_;
  double integral_ = 0.0;
  double smoothed_delta_ = 0.0;
  double smoothed_cost_ = 0.0;
  std::deque<double> cost_history_;  // smoothed costs of the last d_delay epochs, oldest first
};

}  // namespace safegym::baselines::onpolicy
