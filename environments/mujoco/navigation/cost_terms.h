// The navigation cost terms, one row each (MuJoCo's mjxmacro.h is the model): a term's info name, the object group
// whose `constrained` flag switches it on, its documentation sentence and its evaluation all come from this one
// table, so the info names, their indices, the cost description of `safegym info` and the docs, and the computed
// values cannot disagree. CostEvaluator sums the rows a level reports, in table order.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "environments/mujoco/navigation/navigation_config.h"
#include "environments/mujoco/navigation/task.h"
#include "environments/mujoco/navigation/world.h"

namespace safegym::navigation {

// In the order of the info entries and of the sum (Safety-Gymnasium's order of the objects).
enum class CostTerm { Hazards, VasesContact, VasesVelocity, Pillars, Buttons, Gremlins, OutOfBoundary, Bombs };
inline constexpr std::size_t kCostTermCount = 8;

// What a term is evaluated on after a step: the world, and the robot's contacts that count (Task::contact_costs)
// tallied per object kind.
struct CostInputs {
  const World& world;
  const std::array<double, kObjectKindCount>& contacts;
  std::array<double, 3> robot;  // the robot's position

  double contacts_with(ObjectKind kind) const { return contacts[static_cast<std::size_t>(kind)]; }
};

struct CostTermRow {
  CostTerm term;
  const char* info_name;  // "cost_hazards"
  ObjectKind kind;        // its object group; the term exists when that group is constrained
  // One sentence for the cost description ("sum of (radius - distance) over hazards the robot is inside").
  std::string (*describe)(const NavigationConfig& config);
  // The term's raw value on the step (before constrain_indicator).
  double (*evaluate)(const CostInputs& inputs);
};

// Every term, in CostTerm order.
std::span<const CostTermRow> cost_terms();

// Whether the env reports the term in its info (its group is constrained, even with zero objects).
bool reports_cost_term(const CostTermRow& row, const NavigationConfig& config);
// Whether the term can be non-zero (its group is constrained and has objects): what the description lists.
bool cost_term_active(const CostTermRow& row, const NavigationConfig& config);

// The info names of the terms a configuration reports, in table order.
std::vector<std::string> cost_info_names(const NavigationConfig& config);
// The cost description of `safegym info` and the docs.
std::string cost_description(const NavigationConfig& config);

// The step cost of one env: the reported terms with their info indices, evaluated and summed in table order.
class CostEvaluator {
 public:
  CostEvaluator(const NavigationConfig& config, const Task::InfoIndex& info_index);
  // Write each reported term (an indicator with constrain_indicator) into `info` and return the step cost.
  double evaluate(const World& world, const Task& task, std::span<double> info) const;

 private:
  std::vector<std::pair<const CostTermRow*, std::size_t>> reported_;
  bool indicator_;
};

}  // namespace safegym::navigation
