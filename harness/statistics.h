// Summaries of a metric over seeds: mean, standard deviation and a percentile-bootstrap confidence interval.
#pragma once

#include <cstdint>
#include <span>

namespace safegym::harness {

struct SeedSummary {
  int count = 0;
  double mean = 0.0;
  double std = 0.0;     // sample standard deviation (divides by count - 1; 0 for a single value)
  double ci_low = 0.0;  // 95% percentile-bootstrap interval of the mean
  double ci_high = 0.0;
};

inline constexpr int kBootstrapResamples = 10000;
inline constexpr std::uint64_t kBootstrapSeed = 20190101;  // a fixed safegym::Rng seed: same data, same interval

// `values` must not be empty. The interval: draw `resamples` resamples of size n with replacement (a fixed-seed
// safegym::Rng), take each one's mean, and report the 2.5% and 97.5% quantiles of those means (linear
// interpolation between order statistics).
SeedSummary summarize(std::span<const double> values, int resamples = kBootstrapResamples,
                      std::uint64_t seed = kBootstrapSeed);

}  // namespace safegym::harness
