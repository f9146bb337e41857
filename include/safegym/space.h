// Observation and action spaces: a continuous Box, a Discrete set of indices, or (observations only) a Dict of named
// Boxes, each with its own shape and dtype (Gymnasium's spaces.Dict; Safety-Gymnasium's vision ids).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <safegym/rng.h>

namespace safegym {

// The type of a Box's values. Float64 values are passed as doubles. UInt8 values (camera images) are passed as bytes;
// a UInt8 box exists only as a part of a Dict observation space.
enum class DType { Float64, UInt8 };

// "float64" or "uint8", as numpy names them.
const char* to_string(DType dtype);

// A box of real vectors, low[i] <= x[i] <= high[i]; bounds may be infinite. Flattened row-major.
// A UInt8 box has the same integral bounds for every entry, so low and high hold one value each (an image of
// 256 x 256 x 3 would otherwise carry 3 MB of bounds); size() is the product of its shape.
struct Box {
  std::vector<double> low;
  std::vector<double> high;
  std::vector<std::size_t> shape;
  DType dtype = DType::Float64;

  // Entries of a value: the product of the shape.
  std::size_t size() const;

  // A box of the given bounds with shape {low.size()}.
  static Box vector(std::vector<double> low, std::vector<double> high);
  // A box of `size` entries, all with the same bounds.
  static Box uniform(std::size_t size, double low, double high);
  // A rows x cols x channels UInt8 image in 0..255 (rows top to bottom, channels RGB).
  static Box image(std::size_t rows, std::size_t cols, std::size_t channels = 3);
};

// The integers 0 .. n-1. A discrete action is passed as one double holding the index.
struct Discrete {
  long long n = 0;
};

// One named part of a Dict space.
struct DictEntry {
  std::string name;
  Box box;
};

// Named Boxes in a fixed order (observations only). A value of it is two flat arrays: the Float64 entries' values
// one after the other as doubles, and the UInt8 entries' values one after the other as bytes, each in entry order.
struct Dict {
  std::vector<DictEntry> entries;
};

using Space = std::variant<Box, Discrete, Dict>;

// Number of doubles a value of this space occupies (a Discrete value occupies one; a Dict its Float64 entries).
std::size_t flat_size(const Space& space);
// Number of bytes a value of this space occupies: a Dict's UInt8 entries (0 for any other space).
std::size_t byte_size(const Space& space);

// Human-readable form, e.g. "Box(low=[-1], high=[1], shape=(1,))" or "Discrete(2)"; a box of more than 64 entries
// with the same bounds everywhere (an image) as "Box(low=0, high=255, shape=(64,64,3,), dtype=uint8)"; a Dict as
// "Dict(accelerometer: Box(...), vision: Box(...))".
std::string describe(const Space& space);

// Whether a value lies in the space (finite, inside the bounds; integer index for Discrete). `bytes` holds a Dict's
// UInt8 values and must be empty for every other space.
bool contains(const Space& space, std::span<const double> value, std::span<const std::uint8_t> bytes = {});

// Write a uniform sample into `out` (flat_size(space) doubles) and `bytes` (byte_size(space) bytes). Unbounded Box
// dimensions are sampled from a standard normal, bounded-on-one-side ones from an exponential, as Gymnasium does.
void sample(const Space& space, Rng& rng, std::span<double> out, std::span<std::uint8_t> bytes = {});

}  // namespace safegym
