#include "baselines/nn/observation_normalizer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "baselines/nn/parameters.h"

namespace safegym::baselines::nn {

ObservationNormalizer::ObservationNormalizer(int size, bool enabled)
    : enabled_(enabled), mean_(Eigen::VectorXd::Zero(size)), sum_squared_deviations_(Eigen::VectorXd::Zero(size)) {}

void ObservationNormalizer::update(std::span<const double> observation) {
  if (!enabled_) return;
  const Eigen::Map<const Eigen::VectorXd> x(observation.data(), static_cast<Eigen::Index>(observation.size()));
  count_ += 1.0;
  const Eigen::VectorXd delta = x - mean_;
  mean_ += delta / count_;
  sum_squared_deviations_ += delta.cwiseProduct(x - mean_);
}

void ObservationNormalizer::normalize(std::span<const double> observation, Vector<Real>& out) const {
  if (static_cast<int>(observation.size()) != size()) {
    throw std::invalid_argument("observation normalizer: observation of " + std::to_string(observation.size()) +
                                " values, expected " + std::to_string(size()));
  }
  out.resize(size());
  for (int i = 0; i < size(); ++i) {
    double value = observation[static_cast<std::size_t>(i)];
    if (enabled_) {
      const double variance = count_ > 1.0 ? sum_squared_deviations_[i] / count_ : 1.0;
      value = std::clamp((value - mean_[i]) / std::sqrt(variance + 1e-8), -kClip, kClip);
    }
    out[i] = static_cast<Real>(value);
  }
}

void ObservationNormalizer::serialize(harness::StateArchive& archive) {
  archive.section("observation_normalizer");
  archive.f64(count_);
  serialize_values(archive, mean_, "observation mean");
  serialize_values(archive, sum_squared_deviations_, "observation variance");
}

}  // namespace safegym::baselines::nn
