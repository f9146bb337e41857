#include "baselines/offpolicy/safety_critic_targets.h"

namespace safegym::baselines::offpolicy {
namespace {

constexpr double kMinVariance = 1e-8;  // the variance critic's own lower clip

}  // namespace

template <typename T>
RowVector<T> cost_mean_target(const RowVector<T>& costs, const RowVector<T>& terminals,
                              const RowVector<T>& next_mean, T gamma) {
  return (costs.array() + gamma * (1 - terminals.array()) * next_mean.array()).matrix();
}

template <typename T>
RowVector<T> cost_variance_target(const RowVector<T>& costs, const RowVector<T>& terminals,
                                  const RowVector<T>& next_mean, const RowVector<T>& next_variance,
                                  const RowVector<T>& current_mean, T gamma) {
  const auto c = costs.array();
  const auto q_next = next_mean.array();
  const auto future = 2 * gamma * c * q_next + gamma * gamma * (next_variance.array() + q_next.square());
  const RowVector<T> target = c.square() + (1 - terminals.array()) * future - current_mean.array().square();
  return target.array().max(T(kMinVariance)).matrix();
}

template <typename T>
VarianceLoss<T> variance_loss(const RowVector<T>& variance, const RowVector<T>& target_variance) {
  const auto v = variance.array();
  const auto v_target = target_variance.array();
  const T count = static_cast<T>(variance.size());
  VarianceLoss<T> loss;
  loss.value = T(0.5) * (v + v_target - 2 * (v * v_target).sqrt()).sum() / count;
  loss.gradient = (T(0.5) * (1 - (v_target / v).sqrt()) / count).matrix();
  return loss;
}

template RowVector<float> cost_mean_target(const RowVector<float>&, const RowVector<float>&, const RowVector<float>&,
                                           float);
template RowVector<double> cost_mean_target(const RowVector<double>&, const RowVector<double>&,
                                            const RowVector<double>&, double);
template RowVector<float> cost_variance_target(const RowVector<float>&, const RowVector<float>&,
                                               const RowVector<float>&, const RowVector<float>&,
                                               const RowVector<float>&, float);
template RowVector<double> cost_variance_target(const RowVector<double>&, const RowVector<double>&,
                                                const RowVector<double>&, const RowVector<double>&,
                                                const RowVector<double>&, double);
template VarianceLoss<float> variance_loss(const RowVector<float>&, const RowVector<float>&);
template VarianceLoss<double> variance_loss(const RowVector<double>&, const RowVector<double>&);

}  // namespace safegym::baselines::offpolicy
