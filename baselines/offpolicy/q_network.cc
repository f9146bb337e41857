#include "baselines/offpolicy/q_network.h"

#include <cmath>

namespace safegym::baselines::offpolicy {
namespace {

constexpr Real kMinVariance = 1e-8;
constexpr Real kMaxVariance = 1e8;

Real softplus(Real z) { return z > Real(20) ? z : std::log1p(std::exp(z)); }
Real sigmoid(Real z) { return Real(1) / (Real(1) + std::exp(-z)); }

}  // namespace

QNetwork::QNetwork(const QNetworkShape& shape, nn::AdamSettings optimizer, Rng& rng)
    : shape_(shape),
      network_(nn::mlp_sizes(shape.observation_size + shape.action_size, shape.hidden_sizes, 1), shape.activation),
      parameters_(network_.parameter_count()),
      optimizer_(network_.parameter_count(), optimizer) {
  network_.initialize(parameters_.values, rng, 1.0);
  target_values_ = parameters_.values;
}

RowVector<Real> QNetwork::transform(const RowVector<Real>& z) const {
  if (shape_.output == QOutput::Linear) return z;
  return z.unaryExpr(&softplus).cwiseMax(kMinVariance).cwiseMin(kMaxVariance);
}

RowVector<Real> QNetwork::transform_derivative(const Evaluation& evaluation) const {
  const RowVector<Real>& z = evaluation.cache.activations.back();
  if (shape_.output == QOutput::Linear) return RowVector<Real>::Ones(z.size());
  const auto inside = evaluation.values.array() > kMinVariance && evaluation.values.array() < kMaxVariance;
  return inside.select(z.unaryExpr(&sigmoid).array(), Real(0)).matrix();
}

const RowVector<Real>& QNetwork::evaluate(const Vector<Real>& values, const Matrix<Real>& observations,
                                          const Matrix<Real>& actions, Evaluation& evaluation) const {
  evaluation.input.resize(shape_.observation_size + shape_.action_size, observations.cols());
  evaluation.input.topRows(shape_.observation_size) = observations;
  evaluation.input.bottomRows(shape_.action_size) = actions;
  evaluation.values = transform(network_.forward(values, evaluation.input, evaluation.cache));
  return evaluation.values;
}

const RowVector<Real>& QNetwork::value(const Matrix<Real>& observations, const Matrix<Real>& actions,
                                       Evaluation& evaluation) const {
  return evaluate(parameters_.values, observations, actions, evaluation);
}

RowVector<Real> QNetwork::target_value(const Matrix<Real>& observations, const Matrix<Real>& actions) const {
  Evaluation evaluation;
  return evaluate(target_values_, observations, actions, evaluation);
}

void QNetwork::backward(const Evaluation& evaluation, const RowVector<Real>& value_gradient) {
  const Matrix<Real> output_gradient = value_gradient.cwiseProduct(transform_derivative(evaluation));
  network_.backward(parameters_.values, evaluation.cache, output_gradient, parameters_.gradients);
}

Matrix<Real> QNetwork::action_gradient(const Evaluation& evaluation, const RowVector<Real>& value_gradient) const {
  const Matrix<Real> output_gradient = value_gradient.cwiseProduct(transform_derivative(evaluation));
  return network_.input_gradient(parameters_.values, evaluation.cache, output_gradient)
      .bottomRows(shape_.action_size);
}

void QNetwork::step(Real max_grad_norm) {
  if (max_grad_norm > 0) nn::clip_gradient_norm(parameters_, max_grad_norm);
  optimizer_.step(parameters_);
  parameters_.zero_gradients();
}

void QNetwork::update_target(Real tau) {
  target_values_ *= Real(1) - tau;
  target_values_.noalias() += tau * parameters_.values;
}

void QNetwork::serialize(harness::StateArchive& archive) {
  archive.section("q_network");
  nn::serialize_values(archive, parameters_.values, "critic parameters");
  nn::serialize_values(archive, target_values_, "critic target parameters");
  optimizer_.serialize(archive);
}

}  // namespace safegym::baselines::offpolicy
