#include "baselines/onpolicy/surrogate.h"

namespace safegym::baselines::onpolicy {

double surrogate(nn::Policy<Real>& policy, const RolloutBatch& batch, const RowVector<Real>& advantages) {
  RowVector<Real> log_probs;
  policy.log_prob(batch.observations, batch.actions, log_probs);
  return ((log_probs - batch.log_probs).array().exp() * advantages.array()).template cast<double>().mean();
}

nn::Vector<Real> surrogate_gradient(nn::Policy<Real>& policy, const RolloutBatch& batch,
                                    const RowVector<Real>& advantages) {
  RowVector<Real> log_probs;
  policy.log_prob(batch.observations, batch.actions, log_probs);
  const RowVector<Real> ratio = (log_probs - batch.log_probs).array().exp().matrix();
  policy.parameters().zero_gradients();
  policy.backward_log_prob(ratio.cwiseProduct(advantages) / static_cast<Real>(batch.size()));
  return policy.parameters().gradients;
}

}  // namespace safegym::baselines::onpolicy
