// Random number generation owned by each environment.
//
// The generator and every distribution are implemented here rather than taken from <random>, because the
// standard library leaves the output of its distributions to the implementation: a seed must give the
// same rollout whatever compiler or standard library built safegym.
#pragma once

#include <array>
#include <cstdint>

namespace safegym {

// xoshiro256** seeded through splitmix64 (Blackman and Vigna). Small, fast, and its stream is fixed by
// its definition.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { seed_with(seed); }

  // Restart the stream from a seed; the same seed always gives the same stream.
  void seed_with(std::uint64_t seed);

  // Everything that determines the rest of the stream, so a checkpoint can continue it exactly.
  struct State {
    std::array<std::uint64_t, 4> words{};
    double spare_normal = 0.0;
    bool has_spare_normal = false;
  };
  State state() const { return {{state_[0], state_[1], state_[2], state_[3]}, spare_normal_, has_spare_normal_}; }
  void set_state(const State& state);

  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Uniform integer in [0, n); n must be positive.
  std::uint64_t uniform_int(std::uint64_t n);
  // Standard normal (Marsaglia polar method, one spare value kept).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::uint64_t state_[4];
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace safegym
