#include "baselines/offpolicy/safety_weight.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace safegym::baselines::offpolicy {
namespace {

double softplus(double x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }
double sigmoid(double x) { return 1 / (1 + std::exp(-x)); }
// softplus^-1(y) = log(e^y - 1), written to stay accurate for large y.
double inverse_softplus(double y) { return y + std::log(-std::expm1(-y)); }

nn::AdamSettings adam(double learning_rate) {
  nn::AdamSettings settings;
  settings.learning_rate = learning_rate;
  return settings;
}

}  // namespace

SafetyWeight::SafetyWeight(double initial, double learning_rate) : raw_(1), optimizer_(1, adam(learning_rate)) {
  if (!(initial > 0)) {
    throw std::invalid_argument("beta_init = " + std::to_string(initial) +
                                ", expected > 0 (beta = softplus(theta) is positive)");
  }
  raw_.values[0] = inverse_softplus(initial);
}

double SafetyWeight::value() const { return softplus(raw_.values[0]); }

double SafetyWeight::update(const nn::RowVector<nn::Real>& worst_case_costs, double threshold) {
  const double margin = threshold - static_cast<double>(worst_case_costs.mean());
  raw_.gradients[0] = sigmoid(raw_.values[0]) * margin;  // d/dtheta of softplus(theta) * margin
  optimizer_.step(raw_);
  return value();
}

void SafetyWeight::serialize(harness::StateArchive& archive) {
  archive.section("safety_weight");
  nn::serialize_values(archive, raw_.values, "safety weight");
  optimizer_.serialize(archive);
}

}  // namespace safegym::baselines::offpolicy
