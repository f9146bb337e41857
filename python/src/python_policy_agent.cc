#include "python/src/python_policy_agent.h"

namespace safegym::python {
namespace {

const Env& float_observations(const Env& env) {
  if (byte_size(env.observation_space()) > 0) {
    throw py::value_error(env.id() + " has image observation parts (uint8); the scoring harness passes float64 "
                                     "observations only, so score a policy on the state id without 'Vision'");
  }
  return env;
}

}  // namespace

PythonPolicyAgent::PythonPolicyAgent(py::object policy, const Env& env, std::string name, harness::Json config)
    : policy_((float_observations(env), std::move(policy))),
      name_(std::move(name)),
      config_(std::move(config)),
      obs_shape_(space_shape(env.observation_space())),
      actions_(env.action_space(), "policy for " + env.id(), 0) {}

std::span<const double> PythonPolicyAgent::act_batch(std::span<const double> obs, int num_envs, harness::ActMode) {
  // The policy takes one observation at a time, as the single-env harness always called it.
  py::gil_scoped_acquire locked;
  const std::size_t obs_size = obs.size() / static_cast<std::size_t>(num_envs);
  batch_actions_.clear();
  for (int i = 0; i < num_envs; ++i) {
    const std::span<const double> row = obs.subspan(static_cast<std::size_t>(i) * obs_size, obs_size);
    const std::span<const double> action = actions_.convert(policy_(copy_to_array(row, obs_shape_)));
    batch_actions_.insert(batch_actions_.end(), action.begin(), action.end());
  }
  return batch_actions_;
}

}  // namespace safegym::python
