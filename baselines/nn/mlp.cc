#include "baselines/nn/mlp.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/QR>

namespace safegym::baselines::nn {
namespace {

// Applies the activation's derivative, expressed through the activation's output a: tanh' = 1 - a^2,
// relu' = [a > 0].
template <typename T>
void multiply_by_derivative(Activation activation, const Matrix<T>& output, Matrix<T>& gradient) {
  if (activation == Activation::Tanh) {
    gradient.array() *= T(1) - output.array().square();
  } else {
    gradient.array() *= (output.array() > T(0)).template cast<T>();
  }
}

}  // namespace

std::vector<int> mlp_sizes(int input_size, const std::vector<int>& hidden_sizes, int output_size) {
  std::vector<int> sizes{input_size};
  sizes.insert(sizes.end(), hidden_sizes.begin(), hidden_sizes.end());
  sizes.push_back(output_size);
  return sizes;
}

template <typename T>
Mlp<T>::Mlp(std::vector<int> sizes, Activation activation, Eigen::Index offset)
    : sizes_(std::move(sizes)), activation_(activation), offset_(offset) {
  if (sizes_.size() < 2) throw std::invalid_argument("mlp: needs at least an input and an output size");
  Eigen::Index position = offset_;
  for (int layer = 0; layer < layer_count(); ++layer) {
    if (sizes_[layer] < 1 || sizes_[layer + 1] < 1) {
      throw std::invalid_argument("mlp: layer sizes must be >= 1, got " + std::to_string(sizes_[layer]) + " -> " +
                                  std::to_string(sizes_[layer + 1]));
    }
    layer_offsets_.push_back(position);
    position += Eigen::Index{sizes_[layer + 1]} * (sizes_[layer] + 1);
  }
  parameter_count_ = position - offset_;
}

template <typename T>
Eigen::Map<const Matrix<T>> Mlp<T>::weights(const Vector<T>& values, int layer) const {
  return {values.data() + weight_offset(layer), sizes_[layer + 1], sizes_[layer]};
}

template <typename T>
Eigen::Map<const Vector<T>> Mlp<T>::bias(const Vector<T>& values, int layer) const {
  return {values.data() + bias_offset(layer), sizes_[layer + 1]};
}

template <typename T>
void Mlp<T>::initialize(Vector<T>& values, Rng& rng, double output_gain) const {
  for (int layer = 0; layer < layer_count(); ++layer) {
    const int rows = sizes_[layer + 1];
    const int cols = sizes_[layer];
    // The Q factor of a Gaussian matrix (with the signs of R's diagonal folded in) is uniformly orthogonal.
    const int n = std::max(rows, cols);
    Eigen::MatrixXd gaussian(n, std::min(rows, cols));
    for (Eigen::Index i = 0; i < gaussian.size(); ++i) gaussian.data()[i] = rng.normal();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian);
    Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, gaussian.cols());
    for (Eigen::Index k = 0; k < q.cols(); ++k) {
      if (qr.matrixQR()(k, k) < 0) q.col(k) *= -1.0;
    }
    const Eigen::MatrixXd orthogonal = rows >= cols ? Eigen::MatrixXd(q) : Eigen::MatrixXd(q.transpose());
    const double gain = layer + 1 == layer_count() ? output_gain : std::sqrt(2.0);
    Eigen::Map<Matrix<T>>(values.data() + weight_offset(layer), rows, cols) = (gain * orthogonal).cast<T>();
    Eigen::Map<Vector<T>>(values.data() + bias_offset(layer), rows).setZero();
  }
}

template <typename T>
const Matrix<T>& Mlp<T>::forward(const Vector<T>& values, const Matrix<T>& input, Cache& cache) const {
  if (input.rows() != input_size()) {
    throw std::invalid_argument("mlp: input has " + std::to_string(input.rows()) + " rows, expected " +
                                std::to_string(input_size()));
  }
  cache.activations.resize(sizes_.size());
  cache.activations[0] = input;
  for (int layer = 0; layer < layer_count(); ++layer) {
    Matrix<T>& out = cache.activations[layer + 1];
    out.noalias() = weights(values, layer) * cache.activations[layer];
    out.colwise() += bias(values, layer);
    if (layer + 1 < layer_count()) {
      if (activation_ == Activation::Tanh) {
        out = out.array().tanh();
      } else {
        out = out.array().max(T(0));
      }
    }
  }
  return cache.activations.back();
}

template <typename T>
void Mlp<T>::backward(const Vector<T>& values, const Cache& cache, const Matrix<T>& output_gradient,
                      Vector<T>& gradients, Matrix<T>* input_gradient) const {
  backpropagate(values, cache, output_gradient, &gradients, input_gradient);
}

template <typename T>
Matrix<T> Mlp<T>::input_gradient(const Vector<T>& values, const Cache& cache,
                                 const Matrix<T>& output_gradient) const {
  Matrix<T> result;
  backpropagate(values, cache, output_gradient, nullptr, &result);
  return result;
}

template <typename T>
void Mlp<T>::backpropagate(const Vector<T>& values, const Cache& cache, const Matrix<T>& output_gradient,
                           Vector<T>* gradients, Matrix<T>* input_gradient) const {
  Matrix<T> delta = output_gradient;  // dLoss/dz of the current layer
  Matrix<T> previous;
  for (int layer = layer_count() - 1; layer >= 0; --layer) {
    const int rows = sizes_[layer + 1];
    const int cols = sizes_[layer];
    if (gradients != nullptr) {
      Eigen::Map<Matrix<T>>(gradients->data() + weight_offset(layer), rows, cols).noalias() +=
          delta * cache.activations[layer].transpose();
      Eigen::Map<Vector<T>>(gradients->data() + bias_offset(layer), rows) += delta.rowwise().sum();
    }
    if (layer == 0 && input_gradient == nullptr) break;
    previous.noalias() = weights(values, layer).transpose() * delta;
    if (layer > 0) multiply_by_derivative(activation_, cache.activations[layer], previous);
    delta.swap(previous);
  }
  if (input_gradient != nullptr) *input_gradient = std::move(delta);
}

template <typename T>
Matrix<T> Mlp<T>::jvp(const Vector<T>& values, const Cache& cache, const Vector<T>& direction) const {
  Matrix<T> tangent;  // d a_l along the direction; zero for the input
  for (int layer = 0; layer < layer_count(); ++layer) {
    const Eigen::Map<const Matrix<T>> direction_weights(direction.data() + weight_offset(layer), sizes_[layer + 1],
                                                        sizes_[layer]);
    const Eigen::Map<const Vector<T>> direction_bias(direction.data() + bias_offset(layer), sizes_[layer + 1]);
    Matrix<T> z_tangent = direction_weights * cache.activations[layer];
    if (layer > 0) z_tangent.noalias() += weights(values, layer) * tangent;
    z_tangent.colwise() += direction_bias;
    if (layer + 1 < layer_count()) multiply_by_derivative(activation_, cache.activations[layer + 1], z_tangent);
    tangent.swap(z_tangent);
  }
  return tangent;
}

template <typename T>
T Mlp<T>::weight_square_sum(const Vector<T>& values) const {
  T sum = 0;
  for (int layer = 0; layer < layer_count(); ++layer) sum += weights(values, layer).squaredNorm();
  return sum;
}

template <typename T>
void Mlp<T>::add_weight_decay_gradient(const Vector<T>& values, T coefficient, Vector<T>& gradients) const {
  for (int layer = 0; layer < layer_count(); ++layer) {
    const Eigen::Index size = Eigen::Index{sizes_[layer + 1]} * sizes_[layer];
    gradients.segment(weight_offset(layer), size) += T(2) * coefficient * values.segment(weight_offset(layer), size);
  }
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace safegym::baselines::nn
