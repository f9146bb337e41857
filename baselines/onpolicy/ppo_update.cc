#include "baselines/onpolicy/ppo_update.h"

#include <algorithm>
#include <vector>

#include "baselines/onpolicy/critic_fit.h"

namespace safegym::baselines::onpolicy {
namespace {

// The gradient in log_prob of PPO's clipped surrogate on one minibatch, which it returns: the loss is
// -mean(min(r A, clip(r) A)) and its derivative in log_prob is -r A / n where the unclipped term is the minimum (or
// the ratio lies inside the clip range), else 0.
double clipped_surrogate(const RowVector<Real>& ratio, const RowVector<Real>& weights, const PpoSettings& settings,
                         RowVector<Real>& d_log_probs) {
  const Real low = static_cast<Real>(1.0 - settings.clip_ratio);
  const Real high = static_cast<Real>(1.0 + settings.clip_ratio);
  const Real count = static_cast<Real>(ratio.size());
  const RowVector<Real> clipped = ratio.array().min(high).max(low).matrix();
  const RowVector<Real> unclipped_term = ratio.cwiseProduct(weights);
  const RowVector<Real> clipped_term = clipped.cwiseProduct(weights);
  d_log_probs = (unclipped_term.array() <= clipped_term.array()).select(-unclipped_term / count, Real(0));
  return -unclipped_term.cwiseMin(clipped_term).mean();
}

// The actor's side of one pass: an Adam step per minibatch of `order` on the settings' objective; returns the mean
// loss. `start` is the policy's distribution at the start of the update (KlRegularised's reference).
double policy_pass(const PpoNetworks& networks, const RolloutBatch& batch, const RowVector<Real>& advantages,
                   const Matrix<Real>& start, const std::vector<Eigen::Index>& order, const PpoSettings& settings,
                   const AfterPolicyStep& after_policy_step) {
  nn::Policy<Real>& policy = networks.policy;
  const std::size_t size = order.size();
  const std::size_t minibatch = static_cast<std::size_t>(std::max(1, settings.minibatch_size));
  const bool kl_regularised = settings.objective == PolicyObjective::KlRegularised;
  Matrix<Real> observations;
  Matrix<Real> actions;
  Matrix<Real> reference;
  RowVector<Real> old_log_probs;
  RowVector<Real> weights;
  RowVector<Real> log_probs;
  RowVector<Real> d_log_probs;
  RowVector<Real> kl;
  double policy_loss = 0.0;
  int minibatches = 0;
  for (std::size_t begin = 0; begin < size; begin += minibatch) {
    const std::size_t count = std::min(minibatch, size - begin);
    gather_columns(batch.observations, order, begin, count, observations);
    gather_columns(batch.actions, order, begin, count, actions);
    gather_columns(batch.log_probs, order, begin, count, old_log_probs);
    gather_columns(advantages, order, begin, count, weights);
    policy.parameters().zero_gradients();
    policy.log_prob(observations, actions, log_probs);
    const RowVector<Real> ratio = (log_probs - old_log_probs).array().exp().matrix();
    if (!kl_regularised) {
      policy_loss += clipped_surrogate(ratio, weights, settings, d_log_probs);
      policy.backward_log_prob(d_log_probs);
    } else {
      gather_columns(start, order, begin, count, reference);
      policy.reverse_kl(reference, observations, kl);
      const Real threshold = static_cast<Real>(std::min(settings.kl_threshold, 1e30));
      const RowVector<Real> mask = (kl.array() <= threshold).template cast<Real>().matrix();
      const Real n = static_cast<Real>(count);
      policy_loss += (mask.array() * (kl - ratio.cwiseProduct(weights)).array()).mean();
      // d/d log pi of -r A is -r A; d/d KL of KL is 1; each masked and divided by n.
      policy.backward_log_prob((-mask.cwiseProduct(ratio).cwiseProduct(weights) / n).eval());
      policy.backward_reverse_kl((mask / n).eval());
    }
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
      if (!settings.train_critics) return;
      stats.reward_critic_loss = critic_pass(networks.reward_critic, networks.reward_critic_optimizer,
                                             batch.observations, batch.reward_returns, order, settings.minibatch_size,
                                             critic_settings);
    };
    const auto cost_critic_pass = [&] {
      if (!settings.train_critics || networks.cost_critic == nullptr) return;
      stats.cost_critic_loss = critic_pass(*networks.cost_critic, *networks.cost_critic_optimizer, batch.observations,
                                           batch.cost_returns, order, settings.minibatch_size, critic_settings);
    };
    const auto actor_pass = [&] {
      stats.policy_loss = policy_pass(networks, batch, advantages, old_distribution, order, settings,
                                      after_policy_step);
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
