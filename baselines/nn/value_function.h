// A state-value critic: an MLP with one output, trained by least squares on return targets plus an L2 penalty on
// its weights (OmniSafe's critic_norm_coef).
#pragma once

#include "baselines/nn/mlp.h"
#include "baselines/nn/parameters.h"

namespace safegym::baselines::nn {

template <typename T>
class ValueFunction {
 public:
  ValueFunction(int observation_size, const std::vector<int>& hidden_sizes, Activation activation, Rng& rng);

  Parameters<T>& parameters() { return parameters_; }
  const Parameters<T>& parameters() const { return parameters_; }

  T value(const Vector<T>& observation);
  RowVector<T> values(const Matrix<T>& observations);
  // Adds the gradient of mean((V - targets)^2) + l2 * sum(W^2) to parameters().gradients; returns that loss.
  T accumulate_regression_gradient(const Matrix<T>& observations, const RowVector<T>& targets, T l2);

 private:
  Mlp<T> network_;
  Parameters<T> parameters_;
  typename Mlp<T>::Cache cache_;
};

extern template class ValueFunction<float>;
extern template class ValueFunction<double>;

}  // namespace safegym::baselines::nn
