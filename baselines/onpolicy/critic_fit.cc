#include "baselines/onpolicy/critic_fit.h"

#include <algorithm>
#include <numeric>

namespace safegym::baselines::onpolicy {

double critic_step(nn::ValueFunction<Real>& critic, nn::Adam<Real>& optimizer, const Matrix<Real>& observations,
                   const RowVector<Real>& targets, const CriticSettings& settings) {
  critic.parameters().zero_gradients();
  const Real loss =
      critic.accumulate_regression_gradient(observations, targets, static_cast<Real>(settings.critic_l2));
  nn::clip_gradient_norm(critic.parameters(), static_cast<Real>(settings.max_grad_norm));
  optimizer.step(critic.parameters());
  return loss;
}

std::vector<Eigen::Index> shuffled_order(Eigen::Index size, Rng& rng) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(size));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.uniform_int(i)]);
  return order;
}

std::vector<std::vector<Eigen::Index>> shuffled_orders(Eigen::Index size, int count, Rng& rng) {
  std::vector<std::vector<Eigen::Index>> orders;
  orders.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int k = 0; k < count; ++k) orders.push_back(shuffled_order(size, rng));
  return orders;
}

double critic_pass(nn::ValueFunction<Real>& critic, nn::Adam<Real>& optimizer, const Matrix<Real>& observations,
                   const RowVector<Real>& targets, const std::vector<Eigen::Index>& order, int minibatch_size,
                   const CriticSettings& settings) {
  const std::size_t size = order.size();
  const std::size_t minibatch = static_cast<std::size_t>(std::max(1, minibatch_size));
  Matrix<Real> batch_observations;
  RowVector<Real> batch_targets;
  double loss = 0.0;
  int minibatches = 0;
  for (std::size_t begin = 0; begin < size; begin += minibatch) {
    const std::size_t count = std::min(minibatch, size - begin);
    gather_columns(observations, order, begin, count, batch_observations);
    gather_columns(targets, order, begin, count, batch_targets);
    loss += critic_step(critic, optimizer, batch_observations, batch_targets, settings);
    ++minibatches;
  }
  return loss / std::max(1, minibatches);
}

double fit_critic(nn::ValueFunction<Real>& critic, nn::Adam<Real>& optimizer, const Matrix<Real>& observations,
                  const RowVector<Real>& targets, const std::vector<std::vector<Eigen::Index>>& orders,
                  int minibatch_size, const CriticSettings& settings) {
  double loss = 0.0;
  for (const std::vector<Eigen::Index>& order : orders) {
    loss = critic_pass(critic, optimizer, observations, targets, order, minibatch_size, settings);
  }
  return loss;
}

}  // namespace safegym::baselines::onpolicy
