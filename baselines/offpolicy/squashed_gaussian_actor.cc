#include "baselines/offpolicy/squashed_gaussian_actor.h"

#include <cmath>
#include <numbers>

namespace safegym::baselines::offpolicy {
namespace {

// log(1 - tanh(u)^2), without the cancellation of 1 - tanh^2 for large |u|.
Real log_tanh_derivative(Real u) {
  const Real x = Real(-2) * u;
  const Real softplus = x > Real(20) ? x : std::log1p(std::exp(x));
  return Real(2) * (std::numbers::ln2_v<Real> - u - softplus);
}

// Zero where the raw log std was clamped (the clamp has no gradient there).
void mask_clamped(const Matrix<Real>& raw_log_std, Matrix<Real>& log_std_gradient) {
  log_std_gradient = (raw_log_std.array() < kMinLogStd || raw_log_std.array() > kMaxLogStd)
                         .select(Real(0), log_std_gradient.array())
                         .matrix();
}

}  // namespace

SquashedGaussianActor::SquashedGaussianActor(int observation_size, int action_size,
                                             const std::vector<int>& hidden_sizes, nn::Activation activation,
                                             Rng& rng)
    : action_size_(action_size), network_(nn::mlp_sizes(observation_size, hidden_sizes, 2 * action_size), activation) {
  parameters_ = nn::Parameters<Real>(network_.parameter_count());
  // A small output gain starts every state at mean ~0 and std ~1: wide exploration until the critics say more.
  network_.initialize(parameters_.values, rng, 0.01);
}

void SquashedGaussianActor::distribution(const Matrix<Real>& observations, nn::Mlp<Real>::Cache& cache,
                                         Matrix<Real>& mean, Matrix<Real>& log_std) const {
  const Matrix<Real>& output = network_.forward(parameters_.values, observations, cache);
  mean = output.topRows(action_size_);
  log_std = output.bottomRows(action_size_).cwiseMax(kMinLogStd).cwiseMin(kMaxLogStd);
}

void SquashedGaussianActor::sample(const Matrix<Real>& observations, Rng* rng, ActorSample& out) const {
  distribution(observations, out.cache, out.mean, out.log_std);
  out.noise.resize(action_size_, observations.cols());
  for (Eigen::Index i = 0; i < out.noise.size(); ++i) {
    out.noise.data()[i] = rng != nullptr ? static_cast<Real>(rng->normal()) : Real(0);
  }
  const Matrix<Real> pre_squash = out.mean + (out.log_std.array().exp() * out.noise.array()).matrix();
  out.actions = pre_squash.array().tanh();
  const Real half_log_two_pi = Real(0.5) * std::log(Real(2) * std::numbers::pi_v<Real>);
  out.log_probs = (Real(-0.5) * out.noise.array().square() - out.log_std.array() - half_log_two_pi -
                   pre_squash.unaryExpr(&log_tanh_derivative).array())
                      .colwise()
                      .sum();
}

void SquashedGaussianActor::backward(const ActorSample& sample, const Matrix<Real>& action_gradient,
                                     const RowVector<Real>& log_prob_gradient) {
  // With u = mean + std * noise and a = tanh(u): d log pi / du = 2a (the tanh correction; the Gaussian term is
  // constant in u under reparameterisation), d log pi / d log_std = -1 + 2a * std * noise.
  const Matrix<Real> u_gradient =
      (action_gradient.array() * (Real(1) - sample.actions.array().square()) +
       (Real(2) * sample.actions.array()).rowwise() * log_prob_gradient.array())
          .matrix();
  const Matrix<Real> log_std_gradient =
      ((u_gradient.array() * sample.log_std.array().exp() * sample.noise.array()).rowwise() -
       log_prob_gradient.array())
          .matrix();
  backward_distribution(sample.cache, sample.log_std, u_gradient, log_std_gradient, &parameters_.gradients,
                        nullptr);
}

void SquashedGaussianActor::backward_distribution(const nn::Mlp<Real>::Cache& cache, const Matrix<Real>& log_std,
                                                  const Matrix<Real>& mean_gradient,
                                                  const Matrix<Real>& log_std_gradient,
                                                  Vector<Real>* parameter_gradients,
                                                  Matrix<Real>* observation_gradient) const {
  Matrix<Real> output_gradient(2 * action_size_, log_std.cols());
  output_gradient.topRows(action_size_) = mean_gradient;
  Matrix<Real> masked = log_std_gradient;
  mask_clamped(cache.activations.back().bottomRows(action_size_), masked);
  output_gradient.bottomRows(action_size_) = masked;
  if (parameter_gradients != nullptr) {
    network_.backward(parameters_.values, cache, output_gradient, *parameter_gradients, observation_gradient);
  } else if (observation_gradient != nullptr) {
    *observation_gradient = network_.input_gradient(parameters_.values, cache, output_gradient);
  }
}

}  // namespace safegym::baselines::offpolicy
