// The natural-gradient machinery the trust-region agents share (TRPO, TRPO-Lag, PCPO, CPO): the Fisher matrix H of
// the policy on an epoch (the Hessian of the mean KL, with cg_damping added), H^-1 applied by conjugate gradient, and
// the backtracking line search that tries step, decay * step, decay^2 * step, ... and keeps the first the agent's
// acceptance rule takes (or none, leaving the parameters where they were).
#pragma once

#include <functional>

#include "baselines/nn/policy.h"
#include "baselines/onpolicy/rollout_batch.h"

namespace safegym::baselines::onpolicy {

class TrustRegion {
 public:
  // Remembers the batch's observations for the Fisher-vector products (Policy::prepare_fisher).
  TrustRegion(nn::Policy<Real>& policy, const RolloutBatch& batch, double damping, int cg_iters);

  // H^-1 x by cg_iters steps of conjugate gradient.
  nn::Vector<Real> solve(const nn::Vector<Real>& x) const;
  // H x.
  nn::Vector<Real> product(const nn::Vector<Real>& x) const;

 private:
  nn::Policy<Real>& policy_;
  Real damping_;
  int cg_iters_;
};

// What a trial step did, measured on the epoch's batch against the parameters before it.
struct LineSearchTrial {
  double kl = 0.0;           // mean KL(old || trial)
  double reward_gain = 0.0;  // the reward surrogate's rise
  double cost_rise = 0.0;    // the cost surrogate's rise (0 when no cost advantages are given)
};

struct LineSearchSettings {
  int steps = 15;       // trials before giving up
  double decay = 0.8;   // each trial's fraction of the previous one
};

struct LineSearchResult {
  int accepted_at = -1;  // the trial taken (0 = the full step); -1 = none, the parameters are unchanged
  double kl = 0.0;       // its KL
};

// Tries the fractions 1, decay, decay^2, ... of `step` from the policy's current parameters and leaves the policy at
// the first trial `accept` takes (a trial with a non-finite KL is never offered to it). `cost_advantages` may be
// null for agents without a cost surrogate.
LineSearchResult line_search(nn::Policy<Real>& policy, const RolloutBatch& batch, const nn::Vector<Real>& step,
                             const RowVector<Real>& reward_advantages, const RowVector<Real>* cost_advantages,
                             const LineSearchSettings& settings,
                             const std::function<bool(const LineSearchTrial&)>& accept);

}  // namespace safegym::baselines::onpolicy
