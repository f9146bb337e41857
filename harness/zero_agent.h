// `zero`: always the all-zero action: index 0 for a Discrete space, and for a Box 0 clipped into the box in each
// dimension (the box's nearest point to 0), so the agent never relies on the env's clipping.
#pragma once

#include <vector>

#include <safegym/safegym.h>

#include "harness/fixed_policy_agent.h"

namespace safegym::harness {

class ZeroAgent : public FixedPolicyAgent {
 public:
  explicit ZeroAgent(const Space& action_space);

  std::string name() const override { return "zero"; }
  Json config() const override { return Json::object(); }
  std::span<const double> act_batch(std::span<const double> obs, int num_envs, ActMode mode) override;

 private:
  std::vector<double> action_;   // one row
  std::vector<double> actions_;  // what act_batch() returns
};

}  // namespace safegym::harness
