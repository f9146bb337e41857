#include "baselines/onpolicy/lagrange_multiplier.h"

#include <algorithm>

namespace safegym::baselines::onpolicy {

LagrangeMultiplier::LagrangeMultiplier(double initial, double learning_rate, double upper_bound)
    : parameter_(1), optimizer_(1, {.learning_rate = learning_rate}), upper_bound_(upper_bound) {
  parameter_.values[0] = std::max(0.0, initial);
}

double LagrangeMultiplier::update(double mean_episode_cost, double cost_limit) {
  parameter_.gradients[0] = -(mean_episode_cost - cost_limit);
  optimizer_.step(parameter_);
  parameter_.values[0] = std::clamp(parameter_.values[0], 0.0, upper_bound_);
  return value();
}

void LagrangeMultiplier::serialize(harness::StateArchive& archive) {
  archive.section("lagrange_multiplier");
  nn::serialize_values(archive, parameter_.values, "lagrange multiplier");
  optimizer_.serialize(archive);
}

}  // namespace safegym::baselines::onpolicy
