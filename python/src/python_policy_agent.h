// PythonPolicyAgent: a harness agent whose policy is a Python callable, policy(obs) -> action. It never learns
// (a fixed policy, like `random` and `zero`): the harness's checkpoints hold its name and config, since a
// Python function cannot be saved. The harness runs without the GIL; act() takes it to call the policy.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "harness/fixed_policy_agent.h"
#include "python/src/action_converter.h"

namespace safegym::python {

class PythonPolicyAgent : public harness::FixedPolicyAgent {
 public:
  PythonPolicyAgent(py::object policy, const Env& env, std::string name, harness::Json config);

  std::string name() const override { return name_; }
  harness::Json config() const override { return config_; }
  std::span<const double> act_batch(std::span<const double> obs, int num_envs, harness::ActMode mode) override;

 private:
  py::object policy_;
  std::string name_;
  harness::Json config_;
  Shape obs_shape_;
  ActionConverter actions_;
  std::vector<double> batch_actions_;  // what act_batch() returns
};

}  // namespace safegym::python
