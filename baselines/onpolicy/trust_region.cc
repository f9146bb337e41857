#include "baselines/onpolicy/trust_region.h"

#include <cmath>

#include "baselines/nn/conjugate_gradient.h"
#include "baselines/onpolicy/surrogate.h"

namespace safegym::baselines::onpolicy {

using nn::Vector;

TrustRegion::TrustRegion(nn::Policy<Real>& policy, const RolloutBatch& batch, double damping, int cg_iters)
    : policy_(policy), damping_(static_cast<Real>(damping)), cg_iters_(cg_iters) {
  policy_.prepare_fisher(batch.observations);
}

Vector<Real> TrustRegion::product(const Vector<Real>& x) const {
  return policy_.fisher_vector_product(x) + damping_ * x;
}

Vector<Real> TrustRegion::solve(const Vector<Real>& x) const {
  return nn::conjugate_gradient<Real>([this](const Vector<Real>& d) -> Vector<Real> { return product(d); }, x,
                                      cg_iters_);
}

LineSearchResult line_search(nn::Policy<Real>& policy, const RolloutBatch& batch, const Vector<Real>& step,
                             const RowVector<Real>& reward_advantages, const RowVector<Real>* cost_advantages,
                             const LineSearchSettings& settings,
                             const std::function<bool(const LineSearchTrial&)>& accept) {
  const Vector<Real> start = policy.parameters().values;
  const Matrix<Real> old_distribution = policy.distribution(batch.observations);
  const double reward_before = surrogate(policy, batch, reward_advantages);
  const double cost_before = cost_advantages != nullptr ? surrogate(policy, batch, *cost_advantages) : 0.0;
  LineSearchResult result;
  double fraction = 1.0;
  for (int j = 0; j < settings.steps; ++j, fraction *= settings.decay) {
    policy.parameters().values = start + static_cast<Real>(fraction) * step;
    LineSearchTrial trial;
    trial.kl = policy.mean_kl(old_distribution, batch.observations);
    trial.reward_gain = surrogate(policy, batch, reward_advantages) - reward_before;
    if (cost_advantages != nullptr) trial.cost_rise = surrogate(policy, batch, *cost_advantages) - cost_before;
    if (std::isfinite(trial.kl) && accept(trial)) {
      result.accepted_at = j;
      result.kl = trial.kl;
      return result;
    }
  }
  policy.parameters().values = start;
  return result;
}

}  // namespace safegym::baselines::onpolicy
