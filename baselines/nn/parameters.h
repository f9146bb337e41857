// A model's parameters and their gradients as two flat vectors: optimizers, gradient clipping, CPO's conjugate
// gradient and the projection of projected PPO all work on the flat form, and layers view slices of it.
#pragma once

#include <string_view>

#include "baselines/nn/eigen_types.h"
#include "harness/state_archive.h"

namespace safegym::baselines::nn {

template <typename T>
struct Parameters {
  Vector<T> values;
  Vector<T> gradients;

  explicit Parameters(Eigen::Index size = 0) : values(Vector<T>::Zero(size)), gradients(Vector<T>::Zero(size)) {}
  Eigen::Index size() const { return values.size(); }
  void zero_gradients() { gradients.setZero(); }
};

// Scales the gradients down so their Euclidean norm is at most max_norm (PyTorch's clip_grad_norm_); returns the
// norm before clipping.
template <typename T>
T clip_gradient_norm(Parameters<T>& parameters, T max_norm) {
  const T norm = parameters.gradients.norm();
  if (norm > max_norm) parameters.gradients *= max_norm / (norm + T(1e-6));
  return norm;
}

// A vector of parameters (or moments) in a checkpoint: its length, then the values; loading requires the length.
void serialize_values(harness::StateArchive& archive, Vector<float>& values, std::string_view what);
void serialize_values(harness::StateArchive& archive, Vector<double>& values, std::string_view what);

}  // namespace safegym::baselines::nn
