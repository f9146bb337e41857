// Jeffreys divergence D_J(P, Q) = KL(P || Q) + KL(Q || P) between diagonal Gaussians, one pair per column, in closed
// form (spec/baselines.md §7.3): D_J = 1/2 sum_i [(s1^2 + dm^2) / s2^2 + (s2^2 + dm^2) / s1^2 - 2], with dm = m1 - m2,
// and its gradients with respect to both means and both log standard deviations. The smoothing regulariser (SR2L)
// penalises it between the policy at a state and at a perturbed state.
#pragma once

#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::offpolicy {

using nn::Matrix;
using nn::RowVector;

template <typename T>
struct JeffreysDivergence {
  RowVector<T> values;  // one per column
  // The gradient of each column's divergence with respect to that column's parameters (dimension x batch), which
  // is also the gradient of the sum over columns.
  Matrix<T> mean_1_gradient;
  Matrix<T> log_std_1_gradient;
  Matrix<T> mean_2_gradient;
  Matrix<T> log_std_2_gradient;
};

// All four matrices must have the same shape (dimension x batch).
template <typename T>
JeffreysDivergence<T> jeffreys_divergence(const Matrix<T>& mean_1, const Matrix<T>& log_std_1,
                                          const Matrix<T>& mean_2, const Matrix<T>& log_std_2);

extern template JeffreysDivergence<float> jeffreys_divergence(const Matrix<float>&, const Matrix<float>&,
                                                              const Matrix<float>&, const Matrix<float>&);
extern template JeffreysDivergence<double> jeffreys_divergence(const Matrix<double>&, const Matrix<double>&,
                                                               const Matrix<double>&, const Matrix<double>&);

}  // namespace safegym::baselines::offpolicy
