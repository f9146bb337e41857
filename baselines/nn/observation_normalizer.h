// Running mean and variance of the observations (Chan et al.'s parallel update, in double precision), used to
// feed the networks standardized inputs, clipped to +-10 so a rare outlier cannot saturate the first layer.
#pragma once

#include <span>

#include "baselines/nn/eigen_types.h"
#include "harness/state_archive.h"

namespace safegym::baselines::nn {

class ObservationNormalizer {
 public:
  static constexpr double kClip = 10.0;

  ObservationNormalizer(int size, bool enabled);

  // Adds one observation to the statistics (does nothing when disabled).
  void update(std::span<const double> observation);
  // (x - mean) / sqrt(var + 1e-8) clipped to +-kClip with the current statistics; the identity when disabled.
  void normalize(std::span<const double> observation, Vector<Real>& out) const;

  int size() const { return static_cast<int>(mean_.size()); }
  void serialize(harness::StateArchive& archive);

 private:
  bool enabled_;
  double count_ = 0.0;
  Eigen::VectorXd mean_;
  Eigen::VectorXd sum_squared_deviations_;
};

}  // namespace safegym::baselines::nn
