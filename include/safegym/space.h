// Observation and action spaces: a continuous Box or a Discrete set of indices.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <safegym/rng.h>

namespace safegym {

// A box of real vectors, low[i] <= x[i] <= high[i]; bounds may be infinite. Flattened row-major.
struct Box {
  std::vector<double> low;
  std::vector<double> high;
  std::vector<std::size_t> shape;

  // A box of the given bounds with shape {low.size()}.
  static Box vector(std::vector<double> low, std::vector<double> high);
  // A box of `size` entries, all with the same bounds.
  static Box uniform(std::size_t size, double low, double high);
};

// The integers 0 .. n-1. A discrete action is passed as one double holding the index.
struct Discrete {
  long long n = 0;
};

using Space = std::variant<Box, Discrete>;

// Number of doubles a value of this space occupies (a Discrete value occupies one).
std::size_t flat_size(const Space& space);

// Human-readable form, e.g. "Box(low=[-1], high=[1], shape=(1,))" or "Discrete(2)"; a box of more than 64 entries
// with the same bounds everywhere (an image) as "Box(low=0, high=255, shape=(64,64,3,))".
std::string describe(const Space& space);

// Whether `value` lies in the space (finite, inside the bounds; integer index for Discrete).
bool contains(const Space& space, std::span<const double> value);

// Write a uniform sample into `out` (flat_size(space) doubles). Unbounded Box dimensions are sampled
// from a standard normal, bounded-on-one-side ones from an exponential, as Gymnasium does.
void sample(const Space& space, Rng& rng, std::span<double> out);

}  // namespace safegym
