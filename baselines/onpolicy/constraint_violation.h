// c, the violation of the linearised constraint the trust-region agents with a cost constraint (CPO, PCPO) solve
// with, in the units of the setting `constraint_units`:
//   episode   J_c - d, OmniSafe's (the default)
//   per_step  (J_c - d) / mean episode length, the units of a per-step cost surrogate (safety-starter-agents')
// and the line-search settings these agents read from their configs.
#pragma once

#include <string>

#include "baselines/onpolicy/on_policy_agent.h"
#include "baselines/onpolicy/trust_region.h"

namespace safegym::baselines::onpolicy {

enum class ConstraintUnits { Episode, PerStep };

// The config's constraint_units; anything else is an invalid_argument naming the agent and the two choices.
ConstraintUnits parse_constraint_units(const std::string& agent, const harness::Json& settings);

double linearised_violation(ConstraintUnits units, const EpochSummary& epoch, double cost_limit);

// line_search_steps and line_search_decay.
LineSearchSettings line_search_settings(const harness::Json& settings);

}  // namespace safegym::baselines::onpolicy
