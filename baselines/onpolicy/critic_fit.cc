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

double fit_critic(nn::ValueFunction<Real>& critic, nn::Adam<Real>& optimizer, const Matrix<Real>& observations,
                  const RowVector<Real>& targets, int passes, int minibatch_size, const CriticSettings& settings,
                  Rng& rng) {
  const std::size_t size = static_cast<std::size_t>(observations.cols());
  const std::size_t minibatch = static_cast<std::size_t>(std::max(1, minibatch_size));
  Matrix<Real> batch_observations;
  RowVector<Real> batch_targets;
  double loss = 0.0;
  for (int pass = 0; pass < passes; ++pass) {
    const std::vector<Eigen::Index> order = shuffled_order(observations.cols(), rng);
    loss = 0.0;
    int minibatches = 0;
    for (std::size_t begin = 0; begin < size; begin += minibatch) {
      const std::size_t count = std::min(minibatch, size - begin);
      gather_columns(observations, order, begin, count, batch_observations);
      gather_columns(targets, order, begin, count, batch_targets);
      loss += critic_step(critic, optimizer, batch_observations, batch_targets, settings);
      ++minibatches;
    }
    loss /= std::max(1, minibatches);
  }
  return loss;
}

}  // namespace safegym::baselines::onpolicy
