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

void PidLagrangian::save(harness::StateWriter& out) const {
  out.section("pid_lagrangian");
  out.write_f64(lambda_);
  out.write_f64(integral_);
  out.write_f64(smoothed_delta_);
  out.write_f64(smoothed_cost_);
  out.write_f64s(std::vector<double>(cost_history_.begin(), cost_history_.end()));
}

void PidLagrangian::load(harness::StateReader& in) {
  in.section("pid_lagrangian");
  lambda_ = in.read_f64();
  integral_ = in.read_f64();
  smoothed_delta_ = in.read_f64();
  smoothed_cost_ = in.read_f64();
  std::vector<double> history(cost_history_.size());
  in.read_f64s(history, "pid cost history");
  cost_history_.assign(history.begin(), history.end());
}

}  // namespace safegym::baselines::onpolicy
