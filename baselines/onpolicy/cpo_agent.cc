#include "baselines/onpolicy/cpo_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "baselines/nn/conjugate_gradient.h"
#include "baselines/onpolicy/surrogate.h"

namespace safegym::baselines::onpolicy {

using nn::Vector;

namespace {

bool per_step_units(const harness::Json& settings) {
  const std::string units = settings.at("constraint_units").get<std::string>();
  if (units != "per_step" && units != "episode") {
    throw std::invalid_argument("cpo: constraint_units is \"" + units + "\", expected \"per_step\" or \"episode\"");
  }
  return units == "per_step";
}

}  // namespace

CpoAgent::CpoAgent(const harness::AgentContext& context, harness::Json config)
    : OnPolicyAgent("cpo", context, std::move(config)), per_step_units_(per_step_units(settings())) {}

void CpoAgent::update(const RolloutBatch& batch, const EpochSummary& epoch) {
  // The policy's step reads no critic, so the critics are fitted beside it.
  fit_critics(batch, [&] { policy_step(batch, epoch); });
}

void CpoAgent::policy_step(const RolloutBatch& batch, const EpochSummary& epoch) {
  nn::Policy<Real>& pi = policy();
  const RowVector<Real> reward_advantages = standardized_reward_advantages(batch);
  const RowVector<Real> cost_advantages = centred_cost_advantages(batch);
  const Vector<Real> g = surrogate_gradient(pi, batch, reward_advantages);
  const Vector<Real> b = surrogate_gradient(pi, batch, cost_advantages);
  const double delta = setting("target_kl");
  const Real damping = static_cast<Real>(setting("cg_damping"));
  const int cg_iters = settings().at("cg_iters").get<int>();

  pi.prepare_fisher(batch.observations);
  const auto fisher = [&](const Vector<Real>& x) -> Vector<Real> { return pi.fisher_vector_product(x) + damping * x; };
  const Vector<Real> v = nn::conjugate_gradient<Real>(fisher, g, cg_iters);
  const bool cost_gradient_vanishes = b.squaredNorm() <= 1e-8;
  const Vector<Real> w = cost_gradient_vanishes ? Vector<Real>::Zero(b.size())
                                                : nn::conjugate_gradient<Real>(fisher, b, cg_iters);
  CpoQuantities quantities;
  quantities.q = g.dot(v);
  quantities.r = g.dot(w);
  quantities.s = b.dot(w);
  quantities.c = epoch.mean_episode_cost - cost_limit();
  if (per_step_units_) quantities.c /= std::max(1.0, epoch.mean_episode_length);
  quantities.delta = delta;
  quantities.cost_gradient_vanishes = cost_gradient_vanishes;
  last_update_ = {quantities.c, cpo_direction(quantities), -1, 0.0};
  const CpoDirection& direction = last_update_.direction;

  if (direction.kind != CpoCase::NoStep) {
    const Vector<Real> step = static_cast<Real>(direction.v_coefficient) * v +
                              static_cast<Real>(direction.w_coefficient) * w;
    const Vector<Real> start = pi.parameters().values;
    const Matrix<Real> old_distribution = pi.distribution(batch.observations);
    const double reward_before = surrogate(pi, batch, reward_advantages);
    const double cost_before = surrogate(pi, batch, cost_advantages);
    const bool feasible = quantities.c < 0;
    const int tries = settings().at("line_search_steps").get<int>();
    const double decay = setting("line_search_decay");
    double fraction = 1.0;
    for (int j = 0; j < tries; ++j, fraction *= decay) {
      pi.parameters().values = start + static_cast<Real>(fraction) * step;
      const double kl = pi.mean_kl(old_distribution, batch.observations);
      const double reward_gain = surrogate(pi, batch, reward_advantages) - reward_before;
      const double cost_rise = surrogate(pi, batch, cost_advantages) - cost_before;
      const bool accepted = std::isfinite(kl) && kl <= delta && cost_rise <= std::max(-quantities.c, 0.0) &&
                            (!feasible || reward_gain >= 0.0);
      if (accepted) {
        last_update_.line_search_steps = j;
        last_update_.kl = kl;
        break;
      }
    }
    if (last_update_.line_search_steps < 0) pi.parameters().values = start;
  }
}

}  // namespace safegym::baselines::onpolicy
