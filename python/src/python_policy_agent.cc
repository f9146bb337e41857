#include "python/src/python_policy_agent.h"

namespace safegym::python {

PythonPolicyAgent::PythonPolicyAgent(py::object policy, const Env& env, std::string name, harness::Json config)
    : policy_(std::move(policy)),
      name_(std::move(name)),
      config_(std::move(config)),
      obs_shape_(space_shape(env.observation_space())),
      actions_(env.action_space(), "policy for " + env.id(), 0) {}

std::span<const double> PythonPolicyAgent::act(std::span<const double> obs, harness::ActMode) {
  py::gil_scoped_acquire locked;
  return actions_.convert(policy_(copy_to_array(obs, obs_shape_)));
}

}  // namespace safegym::python
