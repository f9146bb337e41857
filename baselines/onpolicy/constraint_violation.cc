#include "baselines/onpolicy/constraint_violation.h"

#include <algorithm>
#include <stdexcept>

namespace safegym::baselines::onpolicy {

ConstraintUnits parse_constraint_units(const std::string& agent, const harness::Json& settings) {
  const std::string units = settings.at("constraint_units").get<std::string>();
  if (units == "episode") return ConstraintUnits::Episode;
  if (units == "per_step") return ConstraintUnits::PerStep;
  throw std::invalid_argument(agent + ": constraint_units is \"" + units + "\", expected \"per_step\" or \"episode\"");
}

double linearised_violation(ConstraintUnits units, const EpochSummary& epoch, double cost_limit) {
  const double c = epoch.mean_episode_cost - cost_limit;
  return units == ConstraintUnits::PerStep ? c / std::max(1.0, epoch.mean_episode_length) : c;
}

LineSearchSettings line_search_settings(const harness::Json& settings) {
  return {settings.at("line_search_steps").get<int>(), settings.at("line_search_decay").get<double>()};
}

}  // namespace safegym::baselines::onpolicy
