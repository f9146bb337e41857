#include "baselines/onpolicy/pcpo_agent.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "baselines/onpolicy/linearised_problem.h"
#include "baselines/onpolicy/trust_region.h"

namespace safegym::baselines::onpolicy {

using nn::Vector;

namespace {

PcpoProjection parse_projection(const harness::Json& settings) {
  const std::string projection = settings.at("projection").get<std::string>();
  if (projection == "kl") return PcpoProjection::Kl;
  if (projection == "l2") return PcpoProjection::L2;
  throw std::invalid_argument("pcpo: projection is \"" + projection + "\", expected \"kl\" or \"l2\"");
}

}  // namespace

PcpoAgent::PcpoAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("pcpo", context, std::move(config)),
      units_(parse_constraint_units("pcpo", settings())),
      projection_(parse_projection(settings())) {}

void PcpoAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  fit_critics(batch, [&] { policy_step(batch, epoch); });
}

void PcpoAgent::policy_step(const RolloutBatch& batch, const EpochSummary& epoch) {
  nn::Policy<Real>& pi = policy();
  const RowVector<Real> reward_advantages = standardized_reward_advantages(batch);
  const RowVector<Real> cost_advantages = centred_cost_advantages(batch);
  const double delta = setting("target_kl");
  const LinearisedProblem problem = linearise(pi, batch, reward_advantages, cost_advantages, setting("cg_damping"),
                                              settings().at("cg_iters").get<int>());
  PcpoQuantities quantities;
  quantities.q = problem.q;
  quantities.r = problem.r;
  quantities.s = problem.s;
  quantities.bb = problem.cost_gradient_vanishes ? 0.0 : static_cast<double>(problem.b.squaredNorm());
  quantities.c = linearised_violation(units_, epoch, cost_limit());
  quantities.delta = delta;
  last_update_ = {quantities.c, pcpo_direction(quantities, projection_), -1, 0.0};
  const PcpoDirection& direction = last_update_.direction;

  const Vector<Real>& correction = projection_ == PcpoProjection::Kl ? problem.w : problem.b;
  const Vector<Real> step = static_cast<Real>(direction.v_coefficient) * problem.v +
                            static_cast<Real>(direction.correction_coefficient) * correction;
  const LineSearchResult search = line_search(
      pi, batch, step, reward_advantages, &cost_advantages, line_search_settings(settings()),
      [&](const LineSearchTrial& trial) {
        return trial.kl <= delta && trial.cost_rise <= std::max(-quantities.c, 0.0);
      });
  last_update_.line_search_steps = search.accepted_at;
  last_update_.kl = search.kl;
}

}  // namespace safegym::baselines::onpolicy
