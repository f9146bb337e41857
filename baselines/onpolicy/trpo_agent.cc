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

TrpoUpdateReport trpo_step(nn::Policy<Real>& policy, const RolloutBatch& batch, const RowVector<Real>& advantages,
                           const harness::Json& settings) {
  const Vector<Real> g = surrogate_gradient(policy, batch, advantages);
  const double delta = settings.at("target_kl").get<double>();
  const TrustRegion region(policy, batch, settings.at("cg_damping").get<double>(), settings.at("cg_iters").get<int>());
  const Vector<Real> v = region.solve(g);
  const double q = static_cast<double>(g.dot(v));
  TrpoUpdateReport report{std::sqrt(2.0 * delta / (q + kEpsilon)), -1, 0.0};
  const Vector<Real> step = static_cast<Real>(report.step_scale) * v;
  const LineSearchResult search =
      line_search(policy, batch, step, advantages, nullptr, line_search_settings(settings),
                  [&](const LineSearchTrial& trial) { return trial.reward_gain >= 0.0 && trial.kl <= delta; });
  report.line_search_steps = search.accepted_at;
  report.kl = search.kl;
  return report;
}

TrpoAgent::TrpoAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("trpo", context, std::move(config)) {}

void TrpoAgent::update(const RolloutBatch& batch, const EpochSummary&) {
  const RowVector<Real> advantages = standardized_reward_advantages(batch);
  fit_critics(batch, [&] { last_update_ = trpo_step(policy(), batch, advantages, settings()); });
}

TrpoLagAgent::TrpoLagAgent(const harness::AgentContext& context, harness::Json config)
    : LagrangianAgent("trpo_lag", context, std::move(config)) {}

void TrpoLagAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  const double lambda = update_multiplier(epoch);
  const RowVector<Real> advantages = penalized_advantages(batch, lambda, /*normalize=*/true);
  fit_critics(batch, [&] { last_update_ = trpo_step(policy(), batch, advantages, settings()); });
}

}  // namespace safegym::baselines::onpolicy
