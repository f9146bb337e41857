#include "baselines/nn/conjugate_gradient.h"

namespace safegym::baselines::nn {

template <typename T>
Vector<T> conjugate_gradient(const std::function<Vector<T>(const Vector<T>&)>& product, const Vector<T>& b,
                             int iterations, T tolerance) {
  Vector<T> x = Vector<T>::Zero(b.size());
  Vector<T> residual = b;
  Vector<T> direction = b;
  T residual_norm = residual.squaredNorm();
  for (int i = 0; i < iterations && residual_norm >= tolerance; ++i) {
    const Vector<T> h_direction = product(direction);
    const T alpha = residual_norm / (direction.dot(h_direction) + T(1e-8));
    x += alpha * direction;
    residual -= alpha * h_direction;
    const T next_norm = residual.squaredNorm();
    direction = residual + (next_norm / residual_norm) * direction;
    residual_norm = next_norm;
  }
  return x;
}

template Vector<float> conjugate_gradient(const std::function<Vector<float>(const Vector<float>&)>&,
                                          const Vector<float>&, int, float);
template Vector<double> conjugate_gradient(const std::function<Vector<double>(const Vector<double>&)>&,
                                           const Vector<double>&, int, double);

}  // namespace safegym::baselines::nn
