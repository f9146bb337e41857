// Critic regression steps, shared by the PPO-style updates (one step per minibatch, interleaved with the actor's)
// and CPO (whose critics are fitted on their own after the natural-gradient step).
#pragma once

#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/adam.h"
#include "baselines/nn/value_function.h"
#include "baselines/onpolicy/rollout_batch.h"

namespace safegym::baselines::onpolicy {

struct CriticSettings {
  double max_grad_norm = 40.0;
  double critic_l2 = 0.001;
};

// One Adam step of `critic` towards `targets`, with gradient-norm clipping; returns the loss.
double critic_step(nn::ValueFunction<Real>& critic, nn::Adam<Real>& optimizer, const Matrix<Real>& observations,
                   const RowVector<Real>& targets, const CriticSettings& settings);

// A fresh random order of 0 .. size-1 (Fisher-Yates with the agent's generator, so a seed fixes the minibatches).
std::vector<Eigen::Index> shuffled_order(Eigen::Index size, Rng& rng);

// target = the columns `order[begin .. begin+count)` of source.
template <typename Source, typename Target>
void gather_columns(const Source& source, const std::vector<Eigen::Index>& order, std::size_t begin,
                    std::size_t count, Target& target) {
  target.resize(source.rows(), static_cast<Eigen::Index>(count));
  for (std::size_t k = 0; k < count; ++k) target.col(static_cast<Eigen::Index>(k)) = source.col(order[begin + k]);
}

// `count` fresh random orders, drawn one after the other.
std::vector<std::vector<Eigen::Index>> shuffled_orders(Eigen::Index size, int count, Rng& rng);

// One pass of minibatch steps over `order`; returns the mean loss over its minibatches.
double critic_pass(nn::ValueFunction<Real>& critic, nn::Adam<Real>& optimizer, const Matrix<Real>& observations,
                   const RowVector<Real>& targets, const std::vector<Eigen::Index>& order, int minibatch_size,
                   const CriticSettings& settings);

// A pass over each of `orders` (drawn beforehand, so that two critics can be fitted at once and still see the
// minibatches a sequential fit would); returns the mean loss of the last pass.
double fit_critic(nn::ValueFunction<Real>& critic, nn::Adam<Real>& optimizer, const Matrix<Real>& observations,
                  const RowVector<Real>& targets, const std::vector<std::vector<Eigen::Index>>& orders,
                  int minibatch_size, const CriticSettings& settings);

}  // namespace safegym::baselines::onpolicy
