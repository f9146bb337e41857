// Conjugate gradient for H x = b with H given only as a product, as TRPO and CPO solve with the Fisher matrix.
#pragma once

#include <functional>

#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::nn {

// `iterations` steps from x = 0, stopping early once the residual's squared norm is below `tolerance`.
template <typename T>
Vector<T> conjugate_gradient(const std::function<Vector<T>(const Vector<T>&)>& product, const Vector<T>& b,
                             int iterations, T tolerance = T(1e-10));

}  // namespace safegym::baselines::nn
