#include "baselines/offpolicy/jeffreys_divergence.h"

#include <stdexcept>
#include <string>

namespace safegym::baselines::offpolicy {
namespace {

std::string shape_of(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

}  // namespace

// With r = s1^2 / s2^2 and p_k = 1 / s_k^2: D_J = 1/2 sum [r + 1/r + dm^2 (p1 + p2) - 2], so
// dD/dm1 = dm (p1 + p2) = -dD/dm2, dD/dlog s1 = r - 1/r - dm^2 p1 and dD/dlog s2 = 1/r - r - dm^2 p2.
template <typename T>
JeffreysDivergence<T> jeffreys_divergence(const Matrix<T>& mean_1, const Matrix<T>& log_std_1,
                                          const Matrix<T>& mean_2, const Matrix<T>& log_std_2) {
  for (const Matrix<T>* other : {&log_std_1, &mean_2, &log_std_2}) {
    if (other->rows() != mean_1.rows() || other->cols() != mean_1.cols()) {
      throw std::invalid_argument("jeffreys_divergence: a mean or log std is " + shape_of(other->rows(), other->cols()) +
                                  ", expected the first mean's " + shape_of(mean_1.rows(), mean_1.cols()));
    }
  }
  const auto difference = (mean_1 - mean_2).array();
  const auto squared_difference = difference.square();
  const auto precision_1 = (-2 * log_std_1.array()).exp();
  const auto precision_2 = (-2 * log_std_2.array()).exp();
  const auto ratio = (2 * (log_std_1 - log_std_2).array()).exp().eval();  // s1^2 / s2^2
  const auto inverse_ratio = ratio.inverse().eval();

  JeffreysDivergence<T> result;
  result.values =
      (T(0.5) * (ratio + inverse_ratio + squared_difference * (precision_1 + precision_2) - 2)).colwise().sum();
  result.mean_1_gradient = (difference * (precision_1 + precision_2)).matrix();
  result.mean_2_gradient = -result.mean_1_gradient;
  result.log_std_1_gradient = (ratio - inverse_ratio - squared_difference * precision_1).matrix();
  result.log_std_2_gradient = (inverse_ratio - ratio - squared_difference * precision_2).matrix();
  return result;
}

template JeffreysDivergence<float> jeffreys_divergence(const Matrix<float>&, const Matrix<float>&,
                                                       const Matrix<float>&, const Matrix<float>&);
template JeffreysDivergence<double> jeffreys_divergence(const Matrix<double>&, const Matrix<double>&,
                                                        const Matrix<double>&, const Matrix<double>&);

}  // namespace safegym::baselines::offpolicy
