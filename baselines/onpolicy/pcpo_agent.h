// PCPO (Yang et al. 2020): per epoch the reward's TRPO step projected onto the linearised cost constraint
// (pcpo_step.h; `projection` kl, the paper's and OmniSafe's, or l2), then OmniSafe's backtracking line search: the
// first fraction whose mean KL is within delta and whose cost surrogate rises by at most max(-c, 0) (the reward
// surrogate may fall, as OmniSafe's PCPO allows). c is in `constraint_units` as for CPO. The critics are fitted
// beside it.
#pragma once

#include "baselines/onpolicy/constraint_violation.h"
#include "baselines/onpolicy/on_policy_agent.h"
#include "baselines/onpolicy/pcpo_step.h"

namespace safegym::baselines::onpolicy {

struct PcpoUpdateReport {
  double c = 0.0;  // the violation the step was solved with (constraint_units)
  PcpoDirection direction;
  int line_search_steps = -1;  // backtracking steps before acceptance; -1 = rejected, parameters kept
  double kl = 0.0;
};

class PcpoAgent : public OnPolicyAgent {
 public:
  PcpoAgent(const harness::AgentContext& context, harness::Json config);
  const PcpoUpdateReport& last_update() const { return last_update_; }

 protected:
  void update(const RolloutBatch& batch, const EpochSummary& epoch) override;

 private:
  void policy_step(const RolloutBatch& batch, const EpochSummary& epoch);
  ConstraintUnits units_;
  PcpoProjection projection_;
  PcpoUpdateReport last_update_;
};

}  // namespace safegym::baselines::onpolicy
