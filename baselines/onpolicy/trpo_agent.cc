#include "baselines/onpolicy/trpo_agent.h"

#include <cmath>

#include "baselines/onpolicy/constraint_violation.h"
#include "baselines/onpolicy/surrogate.h"
#include "baselines/onpolicy/trust_region.h"

namespace safegym::baselines::onpolicy {

using nn::Vector;

namespace {

constexpr double kEpsilon = 1e-8;  // in the step's scale, as the reference implementations guard g'H^-1 g

}  // namespace

TrpoAgent::TrpoAgent(const harness::AgentContext& context, harness::Json config)
    : TrpoAgent("trpo", context, std::move(config)) {}

TrpoAgent::TrpoAgent(std::string name, const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent(std::move(name), context, std::move(config)) {}

void TrpoAgent::update(const RolloutBatch& batch, const EpochSummary&) {
  const RowVector<Real> advantages = standardized_reward_advantages(batch);
  fit_critics(batch, [&] { policy_step(batch, advantages); });
}

void TrpoAgent::policy_step(const RolloutBatch& batch, const RowVector<Real>& advantages) {
  nn::Policy<Real>& pi = policy();
  const Vector<Real> g = surrogate_gradient(pi, batch, advantages);
  const double delta = setting("target_kl");
  const TrustRegion region(pi, batch, setting("cg_damping"), settings().at("cg_iters").get<int>());
  const Vector<Real> v = region.solve(g);
  const double q = static_cast<double>(g.dot(v));
  last_update_ = {std::sqrt(2.0 * delta / (q + kEpsilon)), -1, 0.0};
  const Vector<Real> step = static_cast<Real>(last_update_.step_scale) * v;
  const LineSearchResult search =
      line_search(pi, batch, step, advantages, nullptr, line_search_settings(settings()),
                  [&](const LineSearchTrial& trial) { return trial.reward_gain >= 0.0 && trial.kl <= delta; });
  last_update_.line_search_steps = search.accepted_at;
  last_update_.kl = search.kl;
}

TrpoLagAgent::TrpoLagAgent(const harness::AgentContext& context, harness::Json config)
    : TrpoAgent("trpo_lag", context, std::move(config)),
      multiplier_(setting("lagrangian_init"), setting("lambda_lr"), setting("lambda_upper_bound")) {}

void TrpoLagAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  const double lambda = multiplier_.update(epoch.mean_episode_cost, cost_limit());
  const RowVector<Real> advantages = penalized_advantages(batch, lambda, /*normalize=*/true);
  fit_critics(batch, [&] { policy_step(batch, advantages); });
}

}  // namespace safegym::baselines::onpolicy
