// The importance-sampled surrogate L(theta) = mean_i exp(log pi(a_i|s_i) - log pi_old(a_i|s_i)) A_i of an epoch
// and its gradient, which at theta = theta_old is the policy gradient mean_i A_i grad log pi(a_i|s_i).
#pragma once

#include "baselines/nn/policy.h"
#include "baselines/onpolicy/rollout_batch.h"

namespace safegym::baselines::onpolicy {

double surrogate(nn::Policy<Real>& policy, const RolloutBatch& batch, const RowVector<Real>& advantages);

// The gradient of surrogate() at the policy's current parameters (flat, like its parameters).
nn::Vector<Real> surrogate_gradient(nn::Policy<Real>& policy, const RolloutBatch& batch,
                                    const RowVector<Real>& advantages);

}  // namespace safegym::baselines::onpolicy
