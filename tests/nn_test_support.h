// Shared by the baselines/nn tests (test_nn_gradients.cc, test_nn_optim.cc): random data, central finite
// differences in double precision, and a relative error that compares whole vectors.
#pragma once

#include <algorithm>
#include <functional>

#include <safegym/safegym.h>

#include "baselines/nn/eigen_types.h"

namespace safegym::nn_test {

using baselines::nn::Matrix;
using baselines::nn::RowVector;
using baselines::nn::Vector;

inline Matrix<double> random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double scale = 1.0) {
  Matrix<double> result(rows, cols);
  for (Eigen::Index i = 0; i < result.size(); ++i) result.data()[i] = scale * rng.normal();
  return result;
}

inline Vector<double> random_vector(Eigen::Index size, Rng& rng, double scale = 1.0) {
  return random_matrix(size, 1, rng, scale);
}

// ||a - b|| / max(||a||, ||b||, floor): one number for a whole gradient, so a wrong factor on any block shows up
// while rounding in near-zero entries does not. `floor` keeps an all-zero pair from dividing by zero.
template <typename A, typename B>
double relative_error(const A& a, const B& b, double floor = 1e-12) {
  const double scale = std::max({a.norm(), b.norm(), floor});
  return (a - b).norm() / scale;
}

inline double relative_error(double a, double b, double floor = 1e-12) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor});
}

// The gradient of f at x by central differences, one coordinate at a time.
inline Vector<double> finite_difference_gradient(const std::function<double(const Vector<double>&)>& f,
                                                 const Vector<double>& x, double step = 1e-6) {
  Vector<double> gradient(x.size());
  Vector<double> probe = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    probe[i] = x[i] + step;
    const double up = f(probe);
    probe[i] = x[i] - step;
    const double down = f(probe);
    probe[i] = x[i];
    gradient[i] = (up - down) / (2 * step);
  }
  return gradient;
}

// d/dt f(x + t v) at t = 0 by a central difference, for a matrix-valued f.
inline Matrix<double> finite_difference_directional(const std::function<Matrix<double>(const Vector<double>&)>& f,
                                                    const Vector<double>& x, const Vector<double>& direction,
                                                    double step = 1e-6) {
  return (f(x + step * direction) - f(x - step * direction)) / (2 * step);
}

// The Hessian of f at x times v: coordinate i is the mixed second difference in x_i and along v (four evaluations,
// no first derivative needed), accurate to O(step^2) with rounding of order 1e-16 / step^2.
inline Vector<double> finite_difference_hessian_vector(const std::function<double(const Vector<double>&)>& f,
                                                       const Vector<double>& x, const Vector<double>& direction,
                                                       double step = 1e-4) {
  Vector<double> product(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Vector<double> up = x;
    up[i] += step;
    Vector<double> down = x;
    down[i] -= step;
    const Vector<double> along = step * direction;
    product[i] = (f(up + along) - f(up - along) - f(down + along) + f(down - along)) / (4 * step * step);
  }
  return product;
}

}  // namespace safegym::nn_test
