// A stochastic policy over a flat parameter vector: what the on-policy agents need from it, whatever the action
// space. Batch methods take observations as columns (observation_size x batch) and actions likewise
// (action_size x batch; a discrete action is its index as a number).
//
// log_prob() remembers its batch, so backward_log_prob() can turn dLoss/dlog_prob into parameter gradients
// without a second forward pass; prepare_fisher() likewise remembers the batch the Fisher-vector products use.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/activation.h"
#include "baselines/nn/parameters.h"

namespace safegym::baselines::nn {

template <typename T>
class Policy {
 public:
  virtual ~Policy() = default;

  Parameters<T>& parameters() { return parameters_; }
  const Parameters<T>& parameters() const { return parameters_; }
  virtual int observation_size() const = 0;
  // Numbers per action: the Box's size, or 1 for a discrete index.
  virtual int action_size() const = 0;

  // One action per observation column: a sample (rng set; column by column from the one stream) or the
  // deterministic action (rng null: the mean, or the most likely index), into `actions` (action_size x batch), and
  // their log-probabilities. One forward pass for the whole batch.
  virtual void act(const Matrix<T>& observations, Rng* rng, Matrix<T>& actions, RowVector<T>& log_probs) = 0;

  virtual void log_prob(const Matrix<T>& observations, const Matrix<T>& actions, RowVector<T>& log_probs) = 0;
  // Adds to parameters().gradients the gradient of sum_i d_log_probs_i * log_prob_i over the last log_prob() batch.
  virtual void backward_log_prob(const RowVector<T>& d_log_probs) = 0;

  // What the distribution is at each observation, to compare a later policy with (distribution_size x batch).
  virtual Matrix<T> distribution(const Matrix<T>& observations) = 0;
  // Mean over the batch of KL(old || current), `old` as returned by distribution() on the same observations.
  virtual T mean_kl(const Matrix<T>& old, const Matrix<T>& observations) = 0;
  // Per observation column, KL(current || reference) with `reference` as distribution() gave it on the same
  // observations: the divergence FOCOPS and CUP penalise (the reverse of mean_kl's order). Remembers its batch for
  // backward_reverse_kl().
  virtual void reverse_kl(const Matrix<T>& reference, const Matrix<T>& observations, RowVector<T>& kl) = 0;
  // Adds to parameters().gradients the gradient of sum_i d_kl_i KL_i over the last reverse_kl() batch.
  virtual void backward_reverse_kl(const RowVector<T>& d_kl) = 0;

  // F v with F the Fisher information of the policy at the current parameters, averaged over the batch given to
  // prepare_fisher() (the Hessian of the mean KL at old = current, computed as J' M J with the distribution's own
  // Fisher matrix M, which is exact for these exponential families).
  virtual void prepare_fisher(const Matrix<T>& observations) = 0;
  virtual Vector<T> fisher_vector_product(const Vector<T>& direction) = 0;

 protected:
  Parameters<T> parameters_;
};

struct PolicyShape {
  int observation_size = 0;
  std::vector<int> hidden_sizes;
  Activation activation = Activation::Tanh;
  double init_log_std = 0.0;  // Gaussian policies only
};

// A diagonal Gaussian for a Box action space, a categorical for a Discrete one; initialised from `rng`.
template <typename T>
std::unique_ptr<Policy<T>> make_policy(const Space& action_space, const PolicyShape& shape, Rng& rng);

}  // namespace safegym::baselines::nn
