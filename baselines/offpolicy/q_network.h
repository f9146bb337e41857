// A state-action critic: an MLP on [observation; action] with one output, its parameters, its Adam optimizer and a
// Polyak-averaged target copy. SAC's twin reward critics, SAC-Lag's cost critic and WCSAC's cost mean and variance
// critics are all one of these; the variance critic's output passes through a softplus, clipped to [1e-8, 1e8].
#pragma once

#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/adam.h"
#include "baselines/nn/mlp.h"
#include "baselines/nn/parameters.h"

namespace safegym::baselines::offpolicy {

using nn::Matrix;
using nn::Real;
using nn::RowVector;
using nn::Vector;

enum class QOutput { Linear, Softplus };

struct QNetworkShape {
  int observation_size = 0;
  int action_size = 0;
  std::vector<int> hidden_sizes;
  nn::Activation activation = nn::Activation::Relu;
  QOutput output = QOutput::Linear;
};

class QNetwork {
 public:
  // What value() keeps for backward().
  struct Evaluation {
    nn::Mlp<Real>::Cache cache;
    Matrix<Real> input;   // [observations; actions]
    RowVector<Real> values;
  };

  QNetwork(const QNetworkShape& shape, nn::AdamSettings optimizer, Rng& rng);

  nn::Parameters<Real>& parameters() { return parameters_; }
  const nn::Parameters<Real>& parameters() const { return parameters_; }
  const Vector<Real>& target_values() const { return target_values_; }

  // Q(s, a) of the online network, one per column; the result lives in `evaluation`.
  const RowVector<Real>& value(const Matrix<Real>& observations, const Matrix<Real>& actions,
                               Evaluation& evaluation) const;
  // Q(s, a) of the target network.
  RowVector<Real> target_value(const Matrix<Real>& observations, const Matrix<Real>& actions) const;
  // Adds to parameters().gradients the gradient of a loss given dLoss/dQ per column.
  void backward(const Evaluation& evaluation, const RowVector<Real>& value_gradient);
  // dLoss/daction (action_size x batch) given dLoss/dQ, without touching the parameter gradients.
  Matrix<Real> action_gradient(const Evaluation& evaluation, const RowVector<Real>& value_gradient) const;

  // One optimizer step from the accumulated gradients (clipped to `max_grad_norm` if > 0), then zeroed.
  void step(Real max_grad_norm);
  // target <- (1 - tau) target + tau online.
  void update_target(Real tau);

  void serialize(harness::StateArchive& archive);

 private:
  // The output transform and its derivative at the pre-activation z (zero where the clip is active).
  RowVector<Real> transform(const RowVector<Real>& z) const;
  RowVector<Real> transform_derivative(const Evaluation& evaluation) const;
  const RowVector<Real>& evaluate(const Vector<Real>& values, const Matrix<Real>& observations,
                                  const Matrix<Real>& actions, Evaluation& evaluation) const;

  QNetworkShape shape_;
  nn::Mlp<Real> network_;
  nn::Parameters<Real> parameters_;
  Vector<Real> target_values_;
  nn::Adam<Real> optimizer_;
};

}  // namespace safegym::baselines::offpolicy
