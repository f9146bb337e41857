#include "baselines/onpolicy/cpo_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "baselines/onpolicy/linearised_problem.h"
#include "baselines/onpolicy/trust_region.h"

namespace safegym::baselines::onpolicy {

using nn::Vector;

CpoAgent::CpoAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("cpo", context, std::move(config)), units_(parse_constraint_units("cpo", settings())) {}

void CpoAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  // The policy's step reads no critic, so the critics are fitted beside it.
  fit_critics(batch, [&] { policy_step(batch, epoch); });
}

void CpoAgent::policy_step(const RolloutBatch& batch, const EpochSummary& epoch) {
  nn::Policy<Real>& pi = policy();
  const RowVector<Real> reward_advantages = standardized_reward_advantages(batch);
  const RowVector<Real> cost_advantages = centred_cost_advantages(batch);
  const double delta = setting("target_kl");
  const LinearisedProblem problem = linearise(pi, batch, reward_advantages, cost_advantages, setting("cg_damping"),
                                              settings().at("cg_iters").get<int>());
  CpoQuantities quantities;
  quantities.q = problem.q;
  quantities.r = problem.r;
  quantities.s = problem.s;
  quantities.c = linearised_violation(units_, epoch, cost_limit());
  quantities.delta = delta;
  quantities.cost_gradient_vanishes = problem.cost_gradient_vanishes;
  last_update_ = {quantities.c, cpo_direction(quantities), -1, 0.0};
  const CpoDirection& direction = last_update_.direction;
  if (direction.kind == CpoCase::NoStep) return;

  const Vector<Real> step = static_cast<Real>(direction.v_coefficient) * problem.v +
                            static_cast<Real>(direction.w_coefficient) * problem.w;
  const bool feasible = quantities.c < 0;
  const LineSearchResult search = line_search(
      pi, batch, step, reward_advantages, &cost_advantages, line_search_settings(settings()),
      [&](const LineSearchTrial& trial) {
        return trial.kl <= delta && trial.cost_rise <= std::max(-quantities.c, 0.0) &&
               (!feasible || trial.reward_gain >= 0.0);
      });
  last_update_.line_search_steps = search.accepted_at;
  last_update_.kl = search.kl;
}

}  // namespace safegym::baselines::onpolicy
