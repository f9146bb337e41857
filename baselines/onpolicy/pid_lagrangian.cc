#include "baselines/onpolicy/pid_lagrangian.h"

#include <algorithm>

namespace safegym::baselines::onpolicy {

PidLagrangian::PidLagrangian(PidSettings settings) : settings_(settings), lambda_(settings.initial) {
  // As in the reference: the derivative compares against zero until d_delay epochs have passed.
  cost_history_.assign(static_cast<std::size_t>(std::max(1, settings_.d_delay)), 0.0);
}

double PidLagrangian::update(double mean_episode_cost, double cost_limit) {
  const double delta = mean_episode_cost - cost_limit;
  integral_ = std::max(0.0, integral_ + settings_.ki * delta);
  const double a_p = settings_.delta_p_ema_alpha;
  const double a_d = settings_.delta_d_ema_alpha;
  smoothed_delta_ = a_p * smoothed_delta_ + (1.0 - a_p) * delta;
  smoothed_cost_ = a_d * smoothed_cost_ + (1.0 - a_d) * mean_episode_cost;
  const double derivative = std::max(0.0, smoothed_cost_ - cost_history_.front());
  lambda_ = std::clamp(settings_.kp * smoothed_delta_ + integral_ + settings_.kd * derivative, 0.0,
                       settings_.penalty_max);
  cost_history_.pop_front();
  cost_history_.push_back(smoothed_cost_);
  return lambda_;
}

void PidLagrangian::serialize(harness::StateArchive& archive) {
  archive.section("pid_lagrangian");
  archive.f64(lambda_);
  archive.f64(integral_);
  archive.f64(smoothed_delta_);
  archive.f64(smoothed_cost_);
  std::vector<double> history(cost_history_.begin(), cost_history_.end());
  archive.f64s(history, "pid cost history");
  if (archive.loading()) cost_history_.assign(history.begin(), history.end());
}

}  // namespace safegym::baselines::onpolicy
