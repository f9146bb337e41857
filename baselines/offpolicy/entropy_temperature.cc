#include "baselines/offpolicy/entropy_temperature.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace safegym::baselines::offpolicy {
namespace {

nn::AdamSettings temperature_optimizer(const TemperatureSettings& settings) {
  nn::AdamSettings adam;
  adam.learning_rate = settings.learning_rate;
  return adam;
}

}  // namespace

EntropyTemperature::EntropyTemperature(TemperatureSettings settings)
    : settings_(settings), log_alpha_(1), optimizer_(1, temperature_optimizer(settings)) {
  if (!(settings.initial > 0)) {
    throw std::invalid_argument("entropy temperature: alpha_init must be positive, got " +
                                std::to_string(settings.initial));
  }
  log_alpha_.values[0] = std::log(settings.initial);
}

double EntropyTemperature::value() const { return std::exp(log_alpha_.values[0]); }

void EntropyTemperature::update(double mean_log_prob) {
  if (!settings_.tune) return;
  log_alpha_.gradients[0] = -(mean_log_prob + settings_.target_entropy);
  optimizer_.step(log_alpha_);
  log_alpha_.zero_gradients();
}

void EntropyTemperature::serialize(harness::StateArchive& archive) {
  archive.section("entropy_temperature");
  archive.f64(log_alpha_.values[0]);
  optimizer_.serialize(archive);
}

}  // namespace safegym::baselines::offpolicy
