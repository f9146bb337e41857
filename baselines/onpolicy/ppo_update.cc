#include "baselines/onpolicy/ppo_update.h"

#include <algorithm>
#include <vector>

#include "baselines/onpolicy/critic_fit.h"

namespace safegym::baselines::onpolicy {
namespace {

// The actor's side of one pass: a clipped-surrogate Adam step per minibatch of `order`; returns the mean loss.
double policy_pass(const PpoNetworks& networks, const RolloutBatch& batch, const RowVector<Real>& advantages,
                   const std::vector<Eigen::Index>& order, const PpoSettings& settings,
                   const AfterPolicyStep& after_policy_step) {
  nn::Policy<Real>& policy = networks.policy;
  const std::size_t size = order.size();
  const std::size_t minibatch = static_cast<std::size_t>(std::max(1, settings.minibatch_size));
  const Real low = static_cast<Real>(1.0 - settings.clip_ratio);
  const Real high = static_cast<Real>(1.0 + settings.clip_ratio);
  Matrix<Real> observations;
  Matrix<Real> actions;
  RowVector<Real> old_log_probs;
  RowVector<Real> weights;
  RowVector<Real> log_probs;
  double policy_loss = 0.0;
  int minibatches = 0;
  for (std::size_t begin = 0; begin < size; begin += minibatch) {
    const std::size_t count = std::min(minibatch, size - begin);
    gather_columns(batch.observations, order, begin, count, observations);
    gather_columns(batch.actions, order, begin, count, actions);
    gather_columns(batch.log_probs, order, begin, count, old_log_probs);
    gather_columns(advantages, order, begin, count, weights);
    // Loss -mean(min(r A, clip(r) A)); its derivative in log_prob is -r A / n where the unclipped term is the
    // minimum (or the ratio lies inside the clip range), else 0.
    policy.parameters().zero_gradients();
    policy.log_prob(observations, actions, log_probs);
    const RowVector<Real> ratio = (log_probs - old_log_probs).array().exp().matrix();
    const RowVector<Real> clipped = ratio.array().min(high).max(low).matrix();
    const RowVector<Real> unclipped_term = ratio.cwiseProduct(weights);
    const RowVector<Real> clipped_term = clipped.cwiseProduct(weights);
    policy_loss -= unclipped_term.cwiseMin(clipped_term).mean();
    const RowVector<Real> gradient =
        (unclipped_term.array() <= clipped_term.array()).select(-unclipped_term / static_cast<Real>(count), Real(0));
    policy.backward_log_prob(gradient);
    nn::clip_gradient_norm(policy.parameters(), static_cast<Real>(settings.max_grad_norm));
    networks.policy_optimizer.step(policy.parameters());
    if (after_policy_step) after_policy_step(policy);
    ++minibatches;
  }
  return policy_loss / std::max(1, minibatches);
}

}  // namespace

PpoUpdateStats ppo_update(const PpoNetworks& networks, const RolloutBatch& batch, const RowVector<Real>& advantages,
                          const PpoSettings& settings, Rng& rng, nn::ParallelTasks& tasks,
                          const AfterPolicyStep& after_policy_step) {
  nn::Policy<Real>& policy = networks.policy;
  const Matrix<Real> old_distribution = policy.distribution(batch.observations);
  const CriticSettings critic_settings{settings.max_grad_norm, settings.critic_l2};
  PpoUpdateStats stats;
  for (int pass = 0; pass < settings.update_iters; ++pass) {
    const std::vector<Eigen::Index> order = shuffled_order(batch.size(), rng);
    const auto reward_critic_pass = [&] {
      stats.reward_critic_loss = critic_pass(networks.reward_critic, networks.reward_critic_optimizer,
                                             batch.observations, batch.reward_returns, order, settings.minibatch_size,
                                             critic_settings);
    };
    const auto cost_critic_pass = [&] {
      if (networks.cost_critic == nullptr) return;
      stats.cost_critic_loss = critic_pass(*networks.cost_critic, *networks.cost_critic_optimizer, batch.observations,
                                           batch.cost_returns, order, settings.minibatch_size, critic_settings);
    };
    const auto actor_pass = [&] {
      stats.policy_loss = policy_pass(networks, batch, advantages, order, settings, after_policy_step);
      stats.final_kl = policy.mean_kl(old_distribution, batch.observations);
    };
    // The actor's pass with its KL is about as long as one critic's: it goes first so two threads finish together.
    tasks.run(actor_pass, reward_critic_pass, cost_critic_pass);
    stats.passes = pass + 1;
    if (stats.final_kl > settings.target_kl) break;
  }
  return stats;
}

}  // namespace safegym::baselines::onpolicy
