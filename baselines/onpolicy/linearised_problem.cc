#include "baselines/onpolicy/linearised_problem.h"

#include "baselines/onpolicy/surrogate.h"
#include "baselines/onpolicy/trust_region.h"

namespace safegym::baselines::onpolicy {

LinearisedProblem linearise(nn::Policy<Real>& policy, const RolloutBatch& batch,
                            const RowVector<Real>& reward_advantages, const RowVector<Real>& cost_advantages,
                            double cg_damping, int cg_iters) {
  LinearisedProblem problem;
  problem.g = surrogate_gradient(policy, batch, reward_advantages);
  problem.b = surrogate_gradient(policy, batch, cost_advantages);
  const TrustRegion region(policy, batch, cg_damping, cg_iters);
  problem.v = region.solve(problem.g);
  problem.cost_gradient_vanishes = problem.b.squaredNorm() <= 1e-8;
  problem.w = problem.cost_gradient_vanishes ? nn::Vector<Real>::Zero(problem.b.size()) : region.solve(problem.b);
  problem.q = problem.g.dot(problem.v);
  problem.r = problem.g.dot(problem.w);
  problem.s = problem.b.dot(problem.w);
  return problem;
}

}  // namespace safegym::baselines::onpolicy
