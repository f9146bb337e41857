// The navigation cost terms, one row each (MuJoCo's mjxmacro.h is the model): a term's info name, the object group
// whose `constrained` flag switches it on, and its documentation sentence all come from this one table, so the info
// names, their indices, the cost description of `safegym info` and the docs, and the report of the computed values
// cannot disagree. The computation itself (NavigationEnv::compute_cost) writes each term's value into its slot.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>

#include "environments/mujoco/navigation/navigation_config.h"

namespace safegym::navigation {

// In the order of the info entries and of the sum (Safety-Gymnasium's order of the objects).
enum class CostTerm { Hazards, VasesContact, VasesVelocity, Pillars, Buttons, Gremlins, OutOfBoundary, Bombs };
inline constexpr std::size_t kCostTermCount = 8;

struct CostTermRow {
  CostTerm term;
  const char* info_name;  // "cost_hazards"
  ObjectKind kind;        // its object group; the term exists when that group is constrained
  // One sentence for the cost description ("sum of (radius - distance) over hazards the robot is inside").
  std::string (*describe)(const NavigationConfig& config);
};

// Every term, in CostTerm order.
std::span<const CostTermRow> cost_terms();

// One value per term, indexed by CostTerm.
using CostValues = std::array<double, kCostTermCount>;
inline double& value_of(CostValues& values, CostTerm term) { return values[static_cast<std::size_t>(term)]; }

// Whether the env reports the term in its info (its group is constrained, even with zero objects).
bool reports_cost_term(const CostTermRow& row, const NavigationConfig& config);
// Whether the term can be non-zero (its group is constrained and has objects): what the description lists.
bool cost_term_active(const CostTermRow& row, const NavigationConfig& config);

}  // namespace safegym::navigation
