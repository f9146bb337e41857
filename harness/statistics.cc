#include "harness/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <safegym/safegym.h>

namespace safegym::harness {
namespace {

double mean_of(std::span<const double> values) {
  double sum = 0.0;
  for (const double value : values) sum += value;
  return sum / static_cast<double>(values.size());
}

// Quantile q of sorted data, interpolating linearly between order statistics (numpy's default).
double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

}  // namespace

SeedSummary summarize(std::span<const double> values, int resamples, std::uint64_t seed) {
  if (values.empty()) throw std::invalid_argument("summarize: no values");
  if (resamples < 1) throw std::invalid_argument("summarize: resamples must be >= 1");
  SeedSummary summary;
  summary.count = static_cast<int>(values.size());
  summary.mean = mean_of(values);
  if (values.size() > 1) {
    double squares = 0.0;
    for (const double value : values) squares += (value - summary.mean) * (value - summary.mean);
    summary.std = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }

  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& resample_mean : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) sum += values[rng.uniform_int(values.size())];
    resample_mean = sum / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  summary.ci_low = quantile(means, 0.025);
  summary.ci_high = quantile(means, 0.975);
  return summary;
}

}  // namespace safegym::harness
