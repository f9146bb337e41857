#include "baselines/offpolicy/smoothing_regularizer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "baselines/offpolicy/jeffreys_divergence.h"

namespace safegym::baselines::offpolicy {
namespace {

// The actor's pre-tanh Gaussian at a batch of states, with what backward_distribution() needs.
struct PolicyDistribution {
  nn::Mlp<Real>::Cache cache;
  Matrix<Real> mean;
  Matrix<Real> log_std;
};

PolicyDistribution distribution_at(const SquashedGaussianActor& actor, const Matrix<Real>& observations) {
  PolicyDistribution result;
  actor.distribution(observations, result.cache, result.mean, result.log_std);
  return result;
}

void require_non_negative(double value, const char* what) {
  if (!(value >= 0)) {
    throw std::invalid_argument(std::string(what) + " = " + std::to_string(value) + ", expected >= 0");
  }
}

}  // namespace

SmoothingRegularizer::SmoothingRegularizer(SmoothingSettings settings) : settings_(settings) {
  require_non_negative(settings.epsilon, "smoothing_epsilon");
  require_non_negative(settings.weight, "smoothing_weight");
  require_non_negative(settings.ascent_steps, "smoothing_steps");
}

Matrix<Real> SmoothingRegularizer::perturbed_observations(const SquashedGaussianActor& actor,
                                                          const Matrix<Real>& observations, Rng& rng) const {
  const Real epsilon = static_cast<Real>(settings_.epsilon);
  const auto dimension = static_cast<double>(observations.rows());
  // The random start, uniform in each state's ball: a uniform direction (a normalised Gaussian) at radius
  // eps * U^(1/dimension).
  Matrix<Real> offset(observations.rows(), observations.cols());
  for (Eigen::Index column = 0; column < offset.cols(); ++column) {
    for (Eigen::Index row = 0; row < offset.rows(); ++row) offset(row, column) = static_cast<Real>(rng.normal());
    const Real norm = offset.col(column).norm();
    const Real radius = epsilon * static_cast<Real>(std::pow(rng.uniform(), 1.0 / dimension));
    if (norm > 0) offset.col(column) *= radius / norm;
  }
  if (settings_.ascent_steps > 0) {
    const PolicyDistribution clean = distribution_at(actor, observations);
    const Real step = 2 * epsilon / static_cast<Real>(settings_.ascent_steps);
    Matrix<Real> observation_gradient;
    for (int iteration = 0; iteration < settings_.ascent_steps; ++iteration) {
      const PolicyDistribution shifted = distribution_at(actor, observations + offset);
      const JeffreysDivergence<Real> divergence =
          jeffreys_divergence(clean.mean, clean.log_std, shifted.mean, shifted.log_std);
      actor.backward_distribution(shifted.cache, shifted.log_std, divergence.mean_2_gradient,
                                  divergence.log_std_2_gradient, nullptr, &observation_gradient);
      for (Eigen::Index column = 0; column < offset.cols(); ++column) {
        // A step of fixed length along the normalised gradient, then back onto the ball.
        const Real gradient_norm = observation_gradient.col(column).norm();
        if (gradient_norm > 0) offset.col(column) += (step / gradient_norm) * observation_gradient.col(column);
        const Real norm = offset.col(column).norm();
        if (norm > epsilon) offset.col(column) *= epsilon / norm;
      }
    }
  }
  return observations + offset;
}

Real SmoothingRegularizer::penalty(const SquashedGaussianActor& actor, const Matrix<Real>& observations,
                                   const Matrix<Real>& perturbed, Vector<Real>* parameter_gradients) const {
  const PolicyDistribution clean = distribution_at(actor, observations);
  const PolicyDistribution shifted = distribution_at(actor, perturbed);
  const JeffreysDivergence<Real> divergence =
      jeffreys_divergence(clean.mean, clean.log_std, shifted.mean, shifted.log_std);
  // The symmetrised KL: half of Jeffreys' KL(P || Q) + KL(Q || P).
  const Real scale = Real(0.5) * static_cast<Real>(settings_.weight) / static_cast<Real>(observations.cols());
  if (parameter_gradients != nullptr) {
    actor.backward_distribution(clean.cache, clean.log_std, scale * divergence.mean_1_gradient,
                                scale * divergence.log_std_1_gradient, parameter_gradients, nullptr);
    actor.backward_distribution(shifted.cache, shifted.log_std, scale * divergence.mean_2_gradient,
                                scale * divergence.log_std_2_gradient, parameter_gradients, nullptr);
  }
  return scale * divergence.values.sum();
}

Real SmoothingRegularizer::add_gradient(const SquashedGaussianActor& actor, const Matrix<Real>& observations,
                                        Rng& rng, Vector<Real>& parameter_gradients) const {
  return penalty(actor, observations, perturbed_observations(actor, observations, rng), &parameter_gradients);
}

}  // namespace safegym::baselines::offpolicy
