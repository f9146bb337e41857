#include "baselines/onpolicy/rollout_buffer.h"

#include <stdexcept>

namespace safegym::baselines::onpolicy {

RolloutBuffer::RolloutBuffer(int capacity, int observation_size, int action_size, Discounting reward,
                             Discounting cost)
    : reward_discounting_(reward), cost_discounting_(cost) {
  if (capacity < 1) throw std::invalid_argument("rollout buffer: steps_per_epoch must be >= 1");
  batch_.observations.resize(observation_size, capacity);
  batch_.actions.resize(action_size, capacity);
  for (RowVector<Real>* row : {&batch_.log_probs, &batch_.reward_advantages, &batch_.cost_advantages,
                               &batch_.reward_returns, &batch_.cost_returns, &rewards_, &costs_, &reward_values_,
                               &cost_values_}) {
    row->setZero(capacity);
  }
}

void RolloutBuffer::store(const nn::Vector<Real>& observation, std::span<const Real> action, Real log_prob,
                          Real reward, Real cost, Real reward_value, Real cost_value) {
  if (full()) throw std::logic_error("rollout buffer: store() on a full buffer");
  batch_.observations.col(size_) = observation;
  for (std::size_t j = 0; j < action.size(); ++j) batch_.actions(static_cast<Eigen::Index>(j), size_) = action[j];
  batch_.log_probs[size_] = log_prob;
  rewards_[size_] = reward;
  costs_[size_] = cost;
  reward_values_[size_] = reward_value;
  cost_values_[size_] = cost_value;
  ++size_;
}

void RolloutBuffer::compute_path(const RowVector<Real>& signal, const RowVector<Real>& values, Real last_value,
                                 Discounting discounting, RowVector<Real>& advantages,
                                 RowVector<Real>& returns) const {
  // delta_t = x_t + gamma V_{t+1} - V_t; A_t = delta_t + gamma lambda A_{t+1}; the critic's target is A_t + V_t.
  const Real gamma = static_cast<Real>(discounting.gamma);
  const Real decay = static_cast<Real>(discounting.gamma * discounting.lambda);
  Real next_value = last_value;
  Real advantage = 0;
  for (int t = size_ - 1; t >= path_start_; --t) {
    const Real delta = signal[t] + gamma * next_value - values[t];
    advantage = delta + decay * advantage;
    advantages[t] = advantage;
    returns[t] = advantage + values[t];
    next_value = values[t];
  }
}

void RolloutBuffer::finish_path(Real last_reward_value, Real last_cost_value) {
  compute_path(rewards_, reward_values_, last_reward_value, reward_discounting_, batch_.reward_advantages,
               batch_.reward_returns);
  compute_path(costs_, cost_values_, last_cost_value, cost_discounting_, batch_.cost_advantages,
               batch_.cost_returns);
  path_start_ = size_;
}

void RolloutBuffer::save(harness::StateWriter& out) const {
  out.section("rollout_buffer");
  out.write_i64(size_);
  out.write_i64(path_start_);
  // Only the filled columns: a checkpoint at an epoch boundary stores none.
  auto write_columns = [&](const Matrix<Real>& matrix) {
    out.write_f32s({matrix.data(), static_cast<std::size_t>(matrix.rows() * size_)});
  };
  write_columns(batch_.observations);
  write_columns(batch_.actions);
  for (const RowVector<Real>* row : {&batch_.log_probs, &batch_.reward_advantages, &batch_.cost_advantages,
                                     &batch_.reward_returns, &batch_.cost_returns, &rewards_, &costs_,
                                     &reward_values_, &cost_values_}) {
    out.write_f32s({row->data(), static_cast<std::size_t>(size_)});
  }
}

void RolloutBuffer::load(harness::StateReader& in) {
  in.section("rollout_buffer");
  const std::int64_t size = in.read_i64();
  const std::int64_t path_start = in.read_i64();
  if (size < 0 || size > capacity() || path_start < 0 || path_start > size) {
    in.fail("rollout buffer of " + std::to_string(size) + " steps, expected at most steps_per_epoch = " +
            std::to_string(capacity()));
  }
  size_ = static_cast<int>(size);
  path_start_ = static_cast<int>(path_start);
  auto read_columns = [&](Matrix<Real>& matrix, std::string_view what) {
    in.read_f32s({matrix.data(), static_cast<std::size_t>(matrix.rows() * size_)}, what);
  };
  read_columns(batch_.observations, "buffered observations");
  read_columns(batch_.actions, "buffered actions");
  for (RowVector<Real>* row : {&batch_.log_probs, &batch_.reward_advantages, &batch_.cost_advantages,
                               &batch_.reward_returns, &batch_.cost_returns, &rewards_, &costs_, &reward_values_,
                               &cost_values_}) {
    in.read_f32s({row->data(), static_cast<std::size_t>(size_)}, "buffered values");
  }
}

}  // namespace safegym::baselines::onpolicy
