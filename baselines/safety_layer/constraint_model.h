// The safety layer's linear cost model (Dalal et al. 2018, spec/baselines.md §9.1): a network g(s) ∈ R^|A| with
// c(s') ≈ c(s) + g(s)ᵀa, where c(s) is the cost of the step that arrived in s (0 at an episode start) and c(s') the
// cost of the step taken with action a. Our envs have one cost signal, hence one constraint and one network. It is
// fitted once, by MSE with Adam over shuffled minibatches, on transitions collected with random actions; actions
// enter it in the env's units, so only Box action spaces are supported.
#pragma once

#include <span>
#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/adam.h"
#include "baselines/nn/mlp.h"
#include "baselines/nn/parameters.h"
#include "harness/state_archive.h"

namespace safegym::baselines::safety_layer {

using nn::Matrix;
using nn::Real;
using nn::RowVector;
using nn::Vector;

// What the model is fitted on: (s, a, c(s), c(s')) per step, preallocated for `capacity` steps so collecting
// allocates nothing.
class ConstraintSamples {
 public:
  ConstraintSamples(int capacity, int observation_size, int action_size);

  void store(std::span<const double> observation, std::span<const double> action, double cost, double next_cost);
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(observations_.cols()); }
  bool full() const { return size_ == capacity(); }

  // One column per step; only the first size() columns hold data.
  const Matrix<Real>& observations() const { return observations_; }
  const Matrix<Real>& actions() const { return actions_; }
  const RowVector<Real>& costs() const { return costs_; }
  const RowVector<Real>& next_costs() const { return next_costs_; }

  // The filled part only.
  void serialize(harness::StateArchive& archive);

 private:
  Matrix<Real> observations_;
  Matrix<Real> actions_;
  RowVector<Real> costs_;
  RowVector<Real> next_costs_;
  int size_ = 0;
};

struct ConstraintModelSettings {
  std::vector<int> hidden_sizes{64, 64};
  nn::Activation activation = nn::Activation::Relu;
  double learning_rate = 1e-3;
  int epochs = 50;
  int minibatch_size = 256;
};

class ConstraintModel {
 public:
  // Throws std::invalid_argument if the observation space is not a Box or the action space is Discrete (the model is
  // linear in the action, which needs actions in continuous units). The initial weights are drawn from `rng`.
  ConstraintModel(const Space& observation_space, const Space& action_space, ConstraintModelSettings settings,
                  Rng& rng);

  int observation_size() const { return network_.input_size(); }
  int action_size() const { return network_.output_size(); }

  // `epochs` shuffled passes of Adam steps on the MSE of c(s) + g(s)ᵀa against c(s') over the samples' filled part;
  // returns the mean minibatch loss of the last pass.
  double fit(const ConstraintSamples& samples, Rng& rng);
  // g(s), the cost's sensitivity to the action; valid until the next call.
  std::span<const Real> sensitivity(std::span<const double> observation);

  // Parameters and optimizer moments.
  void serialize(harness::StateArchive& archive);

 private:
  // One Adam step on a minibatch; returns its loss.
  double step(const Matrix<Real>& observations, const Matrix<Real>& actions, const RowVector<Real>& increments);

  ConstraintModelSettings settings_;
  nn::Mlp<Real> network_;
  nn::Parameters<Real> parameters_;
  nn::Adam<Real> optimizer_;
  nn::Mlp<Real>::Cache cache_;
  Matrix<Real> single_observation_;
};

}  // namespace safegym::baselines::safety_layer
