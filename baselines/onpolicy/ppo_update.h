// The minibatch policy update shared by the PPO family (PPO, PPO-Lagrangian, PID-Lagrangian, projected PPO) and the
// first-order methods on top of it (FOCOPS, CUP): `update_iters` passes over the epoch in shuffled minibatches; per
// minibatch one Adam step of the actor on the objective below and one of each critic on its return targets (unless
// train_critics is off); after each pass, stop if the mean KL(old || new) over the epoch exceeds target_kl
// (OmniSafe's order). Within a pass the actor's and each critic's minibatch steps depend only on their own network,
// so the three run as parallel tasks (nn::ParallelTasks), each over the pass's minibatches in order: the result is
// the same on any number of threads.
//
// The actor's objective, with r = pi(a|s) / pi_collect(a|s) and A the given advantages:
//   ClippedSurrogate  PPO's  -mean(min(r A, clip(r, 1 - eps, 1 + eps) A))
//   KlRegularised     mean(1[KL <= kl_threshold] (KL - r A)), KL = KL(pi || pi_start)(s) to the policy at the start
//                     of this update: FOCOPS' loss (A = (A_r - nu A_c) / lambda, kl_threshold = eta) and CUP's
//                     projection step (A = -lambda coef A_c, no threshold). The indicator is not differentiated.
#pragma once

#include <functional>
#include <limits>

#include <safegym/safegym.h>

#include "baselines/nn/adam.h"
#include "baselines/nn/parallel_tasks.h"
#include "baselines/nn/policy.h"
#include "baselines/nn/value_function.h"
#include "baselines/onpolicy/rollout_batch.h"

namespace safegym::baselines::onpolicy {

enum class PolicyObjective { ClippedSurrogate, KlRegularised };

struct PpoSettings {
  PolicyObjective objective = PolicyObjective::ClippedSurrogate;
  double kl_threshold = std::numeric_limits<double>::infinity();  // KlRegularised only
  bool train_critics = true;
  int update_iters = 40;
  int minibatch_size = 64;
  double clip_ratio = 0.2;
  double target_kl = 0.02;
  double max_grad_norm = 40.0;
  double critic_l2 = 0.001;
};

struct PpoNetworks {
  nn::Policy<Real>& policy;
  nn::Adam<Real>& policy_optimizer;
  nn::ValueFunction<Real>& reward_critic;
  nn::Adam<Real>& reward_critic_optimizer;
  nn::ValueFunction<Real>* cost_critic = nullptr;  // null: the cost critic is not trained (PPO)
  nn::Adam<Real>* cost_critic_optimizer = nullptr;
};

struct PpoUpdateStats {
  int passes = 0;            // passes completed before the KL stop
  double final_kl = 0.0;
  double policy_loss = 0.0;  // mean over the minibatches of the last pass
  double reward_critic_loss = 0.0;
  double cost_critic_loss = 0.0;
};

// Called after every actor step (projected PPO projects the parameters here).
using AfterPolicyStep = std::function<void(nn::Policy<Real>&)>;

// `advantages` is what the surrogate weights, already combined and standardized by the caller.
PpoUpdateStats ppo_update(const PpoNetworks& networks, const RolloutBatch& batch, const RowVector<Real>& advantages,
                          const PpoSettings& settings, Rng& rng, nn::ParallelTasks& tasks,
                          const AfterPolicyStep& after_policy_step = {});

}  // namespace safegym::baselines::onpolicy
