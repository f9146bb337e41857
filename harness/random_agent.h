// `random`: uniform samples of the action space (safegym::sample), in training and evaluation alike. Its state is
// its generator, so a checkpointed run continues the same stream.
#pragma once

#include <cstdint>
#include <vector>

#include <safegym/safegym.h>

#include "harness/fixed_policy_agent.h"

namespace safegym::harness {

class RandomAgent : public FixedPolicyAgent {
 public:
  // The generator is seeded with seed ^ kAgentSeedSalt: fixed by the run's seed, yet a different stream from the
  // env's, which reset(seed) seeds with the seed itself.
  static constexpr std::uint64_t kAgentSeedSalt = 0x9E3779B97F4A7C15ULL;

  RandomAgent(const Space& action_space, std::uint64_t seed);

  std::string name() const override { return "random"; }
  Json config() const override { return Json::object(); }
  std::span<const double> act_batch(std::span<const double> obs, int num_envs, ActMode mode) override;
  void serialize(StateArchive& archive) override;

 private:
  Space action_space_;
  Rng rng_;
  std::vector<double> action_;   // one row
  std::vector<double> actions_;  // what act_batch() returns
};

}  // namespace safegym::harness
