#include "baselines/nn/value_function.h"

namespace safegym::baselines::nn {

template <typename T>
ValueFunction<T>::ValueFunction(int observation_size, const std::vector<int>& hidden_sizes, Activation activation,
                                Rng& rng)
    : network_(mlp_sizes(observation_size, hidden_sizes, 1), activation),
      parameters_(network_.parameter_count()) {
  network_.initialize(parameters_.values, rng, 1.0);
}

template <typename T>
T ValueFunction<T>::value(const Vector<T>& observation) {
  return network_.forward(parameters_.values, observation, cache_)(0, 0);
}

template <typename T>
RowVector<T> ValueFunction<T>::values(const Matrix<T>& observations) {
  return network_.forward(parameters_.values, observations, cache_).row(0);
}

template <typename T>
T ValueFunction<T>::accumulate_regression_gradient(const Matrix<T>& observations, const RowVector<T>& targets, T l2) {
  const Matrix<T>& predictions = network_.forward(parameters_.values, observations, cache_);
  const Matrix<T> error = predictions - targets;
  const T batch = static_cast<T>(observations.cols());
  network_.backward(parameters_.values, cache_, (T(2) / batch) * error, parameters_.gradients);
  network_.add_weight_decay_gradient(parameters_.values, l2, parameters_.gradients);
  return error.squaredNorm() / batch + l2 * network_.weight_square_sum(parameters_.values);
}

template class ValueFunction<float>;
template class ValueFunction<double>;

}  // namespace safegym::baselines::nn
