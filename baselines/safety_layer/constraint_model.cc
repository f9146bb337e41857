#include "baselines/safety_layer/constraint_model.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "baselines/onpolicy/critic_fit.h"

namespace safegym::baselines::safety_layer {
namespace {

int observation_size_of(const Space& space) {
  if (!std::holds_alternative<Box>(space)) {
    throw std::invalid_argument("the safety layer's constraint model needs a Box observation space, got Discrete");
  }
  return static_cast<int>(flat_size(space));
}

int action_size_of(const Space& space) {
  if (!std::holds_alternative<Box>(space)) {
    throw std::invalid_argument(
        "the safety layer's constraint model c(s') = c(s) + g(s)'a needs a Box (continuous) action space, got "
        "Discrete");
  }
  return static_cast<int>(flat_size(space));
}

void store_column(std::span<const double> values, Matrix<Real>& matrix, int column, const char* what) {
  if (values.size() != static_cast<std::size_t>(matrix.rows())) {
    throw std::invalid_argument(std::string("constraint samples: the ") + what + " has " +
                                std::to_string(values.size()) + " entries, expected " +
                                std::to_string(matrix.rows()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    matrix(static_cast<Eigen::Index>(i), column) = static_cast<Real>(values[i]);
  }
}

// The first `columns` columns of a column-major matrix, as one contiguous span.
template <typename Dense>
std::span<Real> leading_columns(Dense& matrix, int columns) {
  return {matrix.data(), static_cast<std::size_t>(matrix.rows() * columns)};
}

nn::AdamSettings adam_with_rate(double learning_rate) {
  nn::AdamSettings settings;
  settings.learning_rate = learning_rate;
  return settings;
}

}  // namespace

ConstraintSamples::ConstraintSamples(int capacity, int observation_size, int action_size)
    : observations_(Matrix<Real>::Zero(observation_size, capacity)),
      actions_(Matrix<Real>::Zero(action_size, capacity)),
      costs_(RowVector<Real>::Zero(capacity)),
      next_costs_(RowVector<Real>::Zero(capacity)) {}

void ConstraintSamples::store(std::span<const double> observation, std::span<const double> action, double cost,
                              double next_cost) {
  if (full()) throw std::logic_error("constraint samples: all " + std::to_string(capacity()) + " steps are filled");
  store_column(observation, observations_, size_, "observation");
  store_column(action, actions_, size_, "action");
  costs_[size_] = static_cast<Real>(cost);
  next_costs_[size_] = static_cast<Real>(next_cost);
  ++size_;
}

void ConstraintSamples::serialize(harness::StateArchive& archive) {
  archive.section("constraint_samples");
  std::int64_t size = size_;
  archive.i64(size);
  if (size < 0 || size > capacity()) {
    archive.fail(std::to_string(size) + " constraint samples, expected 0 to " + std::to_string(capacity()));
  }
  if (archive.loading()) size_ = static_cast<int>(size);
  archive.f32s(leading_columns(observations_, size_), "constraint sample observations");
  archive.f32s(leading_columns(actions_, size_), "constraint sample actions");
  archive.f32s(leading_columns(costs_, size_), "constraint sample costs");
  archive.f32s(leading_columns(next_costs_, size_), "constraint sample next costs");
}

ConstraintModel::ConstraintModel(const Space& observation_space, const Space& action_space,
                                 ConstraintModelSettings settings, Rng& rng)
    : settings_(std::move(settings)),
      network_(nn::mlp_sizes(observation_size_of(observation_space), settings_.hidden_sizes,
                             action_size_of(action_space)),
               settings_.activation),
      parameters_(network_.parameter_count()),
      optimizer_(network_.parameter_count(), adam_with_rate(settings_.learning_rate)),
      single_observation_(network_.input_size(), 1) {
  network_.initialize(parameters_.values, rng, 1.0);
}

double ConstraintModel::step(const Matrix<Real>& observations, const Matrix<Real>& actions,
                             const RowVector<Real>& increments) {
  const Matrix<Real>& sensitivities = network_.forward(parameters_.values, observations, cache_);
  const RowVector<Real> errors = (sensitivities.array() * actions.array()).colwise().sum().matrix() - increments;
  const Real batch = static_cast<Real>(observations.cols());
  // d(mean squared error)/dg(s_j) = 2 error_j a_j / batch.
  const Matrix<Real> output_gradient = (actions.array().rowwise() * (Real(2) * errors.array() / batch)).matrix();
  parameters_.zero_gradients();
  network_.backward(parameters_.values, cache_, output_gradient, parameters_.gradients);
  optimizer_.step(parameters_);
  return static_cast<double>(errors.squaredNorm() / batch);
}

double ConstraintModel::fit(const ConstraintSamples& samples, Rng& rng) {
  const std::size_t size = static_cast<std::size_t>(samples.size());
  if (size == 0) throw std::invalid_argument("the constraint model needs at least one sample to fit, got none");
  const std::size_t minibatch = static_cast<std::size_t>(std::max(1, settings_.minibatch_size));
  // The model predicts the increment c(s') - c(s).
  const RowVector<Real> increments = samples.next_costs() - samples.costs();
  Matrix<Real> batch_observations;
  Matrix<Real> batch_actions;
  RowVector<Real> batch_increments;
  double loss = 0.0;
  for (int epoch = 0; epoch < settings_.epochs; ++epoch) {
    const std::vector<Eigen::Index> order = onpolicy::shuffled_order(samples.size(), rng);
    loss = 0.0;
    int minibatches = 0;
    for (std::size_t begin = 0; begin < size; begin += minibatch) {
      const std::size_t count = std::min(minibatch, size - begin);
      onpolicy::gather_columns(samples.observations(), order, begin, count, batch_observations);
      onpolicy::gather_columns(samples.actions(), order, begin, count, batch_actions);
      onpolicy::gather_columns(increments, order, begin, count, batch_increments);
      loss += step(batch_observations, batch_actions, batch_increments);
      ++minibatches;
    }
    loss /= std::max(1, minibatches);
  }
  return loss;
}

std::span<const Real> ConstraintModel::sensitivity(std::span<const double> observation) {
  if (observation.size() != static_cast<std::size_t>(observation_size())) {
    throw std::invalid_argument("constraint model: the observation has " + std::to_string(observation.size()) +
                                " entries, expected " + std::to_string(observation_size()));
  }
  for (std::size_t i = 0; i < observation.size(); ++i) {
    single_observation_(static_cast<Eigen::Index>(i), 0) = static_cast<Real>(observation[i]);
  }
  const Matrix<Real>& output = network_.forward(parameters_.values, single_observation_, cache_);
  return {output.data(), static_cast<std::size_t>(output.size())};
}

void ConstraintModel::serialize(harness::StateArchive& archive) {
  archive.section("constraint_model");
  nn::serialize_values(archive, parameters_.values, "constraint model parameters");
  optimizer_.serialize(archive);
}

}  // namespace safegym::baselines::safety_layer
