// The matrix types of baselines/nn. Batches are column-major with one sample per column (features x batch), so a
// layer is one matrix product W * X and its gradients are two more.
#pragma once

#include <Eigen/Core>

namespace safegym::baselines::nn {

template <typename T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <typename T>
using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T>
using RowVector = Eigen::Matrix<T, 1, Eigen::Dynamic>;

// The agents train in single precision (as PyTorch does by default); the gradient checks run in double.
using Real = float;

}  // namespace safegym::baselines::nn
