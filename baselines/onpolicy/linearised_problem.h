// The quantities of the linearised constrained problem CPO and PCPO solve on an epoch (Achiam et al. 2017's
// notation): g and b, the gradients of the reward and cost surrogates; v = H^-1 g and w = H^-1 b by conjugate
// gradient with the damped Fisher matrix H; q = g'v, r = g'w, s = b'w. When b vanishes (b'b <= 1e-8) w is 0 and
// there is no cost direction to follow.
#pragma once

#include "baselines/nn/policy.h"
#include "baselines/onpolicy/rollout_batch.h"

namespace safegym::baselines::onpolicy {

struct LinearisedProblem {
  nn::Vector<Real> g, b, v, w;
  double q = 0.0, r = 0.0, s = 0.0;
  bool cost_gradient_vanishes = false;
};

// The gradients first, then the Fisher matrix on the batch (TrustRegion), since a gradient's backward pass would
// overwrite what the Fisher-vector products remember.
LinearisedProblem linearise(nn::Policy<Real>& policy, const RolloutBatch& batch,
                            const RowVector<Real>& reward_advantages, const RowVector<Real>& cost_advantages,
                            double cg_damping, int cg_iters);

}  // namespace safegym::baselines::onpolicy
