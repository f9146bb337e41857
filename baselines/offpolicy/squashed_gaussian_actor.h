// SAC's actor (Haarnoja et al. 2018): an MLP gives a Gaussian's mean and log standard deviation (clamped to
// [-20, 2]) per state; an action is a = tanh(mean + std * noise), so it lies in [-1, 1] per coordinate and the agent
// rescales it to the env's box. log pi(a|s) includes the tanh change of variables, computed stably as
// log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)). Gradients flow by reparameterisation: the noise is kept in the
// sample, and backward() takes dLoss/daction and dLoss/dlog_pi.
#pragma once

#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/mlp.h"
#include "baselines/nn/parameters.h"

namespace safegym::baselines::offpolicy {

using nn::Matrix;
using nn::Real;
using nn::RowVector;
using nn::Vector;

inline constexpr Real kMinLogStd = -20;
inline constexpr Real kMaxLogStd = 2;

// One batch of sampled actions and everything backward() needs.
struct ActorSample {
  nn::Mlp<Real>::Cache cache;
  Matrix<Real> mean;
  Matrix<Real> log_std;  // clamped
  Matrix<Real> noise;    // standard normal; zero for the deterministic action
  Matrix<Real> actions;  // tanh(mean + std * noise)
  RowVector<Real> log_probs;
};

class SquashedGaussianActor {
 public:
  SquashedGaussianActor(int observation_size, int action_size, const std::vector<int>& hidden_sizes,
                        nn::Activation activation, Rng& rng);

  nn::Parameters<Real>& parameters() { return parameters_; }
  const nn::Parameters<Real>& parameters() const { return parameters_; }
  int action_size() const { return action_size_; }
  const nn::Mlp<Real>& network() const { return network_; }

  // Samples one action per column of `observations` with noise from `rng`, or the deterministic action
  // tanh(mean) when `rng` is null.
  void sample(const Matrix<Real>& observations, Rng* rng, ActorSample& out) const;
  // Adds to parameters().gradients the gradient of a loss given its derivatives with respect to the sample's
  // actions (action_size x batch) and log-probabilities (1 x batch).
  void backward(const ActorSample& sample, const Matrix<Real>& action_gradient,
                const RowVector<Real>& log_prob_gradient);

  // The Gaussian before the squash (mean; clamped log std), for divergences between states.
  void distribution(const Matrix<Real>& observations, nn::Mlp<Real>::Cache& cache, Matrix<Real>& mean,
                    Matrix<Real>& log_std) const;
  // Adds the parameter gradient of a loss given dLoss/dmean and dLoss/dlog_std at the distribution() whose cache
  // and (clamped) log_std are passed; writes dLoss/dobservation if `observation_gradient` is set.
  void backward_distribution(const nn::Mlp<Real>::Cache& cache, const Matrix<Real>& log_std,
                             const Matrix<Real>& mean_gradient, const Matrix<Real>& log_std_gradient,
                             Vector<Real>* parameter_gradients, Matrix<Real>* observation_gradient) const;

 private:
  int action_size_;
  nn::Mlp<Real> network_;  // outputs [mean; log_std] (2 * action_size rows)
  nn::Parameters<Real> parameters_;
};

}  // namespace safegym::baselines::offpolicy
