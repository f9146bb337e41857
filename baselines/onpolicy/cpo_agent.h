// CPO (Achiam et al. 2017): per epoch, the reward and cost policy gradients g and b, conjugate gradient with the
// Fisher matrix, the closed-form step of cpo_step.h, and a backtracking line search that accepts a step only if
// the KL stays within delta, the cost surrogate rises by at most max(-c, 0), and, when feasible, the reward
// surrogate does not fall. The critics are then fitted on the epoch.
//
// c, the linearised constraint's violation, by the setting `constraint_units`:
//   episode   J_c - d, OmniSafe's (the default): in a 1000-step task 1000 times the per-step form, so nearly every
//             epoch above d takes the pure recovery step and every epoch below it the plain trust-region step
//   per_step  (J_c - d) / mean episode length: b is the gradient of a per-step surrogate, so the slack is put in
//             per-step units too (safety-starter-agents' choice). On PointGoal1 it leaves CPO at about twice d
//             (docs/baselines.md has both on the same seeds).
#pragma once

#include "baselines/onpolicy/constraint_violation.h"
#include "baselines/onpolicy/cpo_step.h"
#include "baselines/onpolicy/on_policy_agent.h"

namespace safegym::baselines::onpolicy {

struct CpoUpdateReport {
  double c = 0.0;  // the constraint's violation the step was solved with (constraint_units)
  CpoDirection direction;
  int line_search_steps = -1;  // backtracking steps before acceptance; -1 = rejected, parameters kept
  double kl = 0.0;
};

class CpoAgent : public OnPolicyAgent {
 public:
  CpoAgent(const harness::AgentContext& context, harness::Json config);
  const CpoUpdateReport& last_update() const { return last_update_; }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  // The natural-gradient step with its line search (no critic, no generator).
  void policy_step(const RolloutBatch& batch, const EpochSummary& epoch);
  ConstraintUnits units_;
  CpoUpdateReport last_update_;
};

}  // namespace safegym::baselines::onpolicy
