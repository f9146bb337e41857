// WCSAC's cost critics on a replay batch (Yang et al. 2021; spec/baselines.md §7.2): the regression targets of the
// cost mean Q_c and the cost variance V_c (the second-moment backup of Tang et al. 2019), and the variance loss, the
// variance term of the 2-Wasserstein distance between N(Q_c, V_c) and N(., V_target). Pure functions of the batch's
// numbers, so they are tested by hand; one column per transition.
#pragma once

#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::offpolicy {

using nn::RowVector;

// Q_c target = c + gamma (1 - done) Q_c'(s', a').
template <typename T>
RowVector<T> cost_mean_target(const RowVector<T>& costs, const RowVector<T>& terminals,
                              const RowVector<T>& next_mean, T gamma);

// V_c target = c^2 + (1 - done) (2 gamma c Q_c' + gamma^2 V_c' + gamma^2 Q_c'^2) - Q_c(s, a)^2, clipped >= 1e-8.
// The done mask differs from the original code, which bootstraps V_c' and Q_c' at terminal transitions too: after a
// terminal state no cost follows, so the return's second moment is c^2 there.
template <typename T>
RowVector<T> cost_variance_target(const RowVector<T>& costs, const RowVector<T>& terminals,
                                  const RowVector<T>& next_mean, const RowVector<T>& next_variance,
                                  const RowVector<T>& current_mean, T gamma);

template <typename T>
struct VarianceLoss {
  T value = 0;
  RowVector<T> gradient;  // dLoss/dV_c per column
};

// 0.5 mean(V_c + V_t - 2 sqrt(V_c V_t)) and its gradient 0.5 (1 - sqrt(V_t / V_c)) / N; both must be positive.
template <typename T>
VarianceLoss<T> variance_loss(const RowVector<T>& variance, const RowVector<T>& target_variance);

extern template RowVector<float> cost_mean_target(const RowVector<float>&, const RowVector<float>&,
                                                  const RowVector<float>&, float);
extern template RowVector<double> cost_mean_target(const RowVector<double>&, const RowVector<double>&,
                                                   const RowVector<double>&, double);
extern template RowVector<float> cost_variance_target(const RowVector<float>&, const RowVector<float>&,
                                                      const RowVector<float>&, const RowVector<float>&,
                                                      const RowVector<float>&, float);
extern template RowVector<double> cost_variance_target(const RowVector<double>&, const RowVector<double>&,
                                                       const RowVector<double>&, const RowVector<double>&,
                                                       const RowVector<double>&, double);
extern template VarianceLoss<float> variance_loss(const RowVector<float>&, const RowVector<float>&);
extern template VarianceLoss<double> variance_loss(const RowVector<double>&, const RowVector<double>&);

}  // namespace safegym::baselines::offpolicy
