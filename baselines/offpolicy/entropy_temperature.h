// SAC's entropy temperature alpha: fixed, or tuned (Haarnoja et al. 2018, "SAC algorithms and applications") by
// Adam on the loss -log(alpha) * mean(log pi + target_entropy), which raises alpha while the policy's entropy is
// below the target and lowers it above. The parameter is log(alpha), so alpha stays positive.
#pragma once

#include "baselines/nn/adam.h"
#include "baselines/nn/parameters.h"

namespace safegym::baselines::offpolicy {

struct TemperatureSettings {
  double initial = 0.2;
  bool tune = true;
  double learning_rate = 3e-4;
  double target_entropy = -1.0;  // usually -|A|
};

class EntropyTemperature {
 public:
  explicit EntropyTemperature(TemperatureSettings settings);

  double value() const;
  // One step from a batch's mean log pi(a|s) (nothing happens when not tuned).
  void update(double mean_log_prob);

  void serialize(harness::StateArchive& archive);

 private:
  TemperatureSettings settings_;
  nn::Parameters<double> log_alpha_;
  nn::Adam<double> optimizer_;
};

}  // namespace safegym::baselines::offpolicy
