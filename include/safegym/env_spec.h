// The static description of a registered environment, and of one configured instance of it.
#pragma once

#include <string>
#include <vector>

#include <safegym/params.h>

namespace safegym {

struct EnvSpec {
  std::string id;                  // "SafetyCartPole-v0"
  std::string description;         // one paragraph: what the task is
  std::string reward_description;  // how the reward is computed
  std::string cost_description;    // how the cost is computed
  int max_episode_steps = 0;       // truncation limit (the `max_episode_steps` parameter, if given)
  double cost_limit = 0.0;         // default cost budget per episode
  double reference_gamma = 1.0;    // discount used by the reference results
  bool hard_constraint = false;    // any cost is a failure; the headline metric is the failure rate
  // An action outside the box acts as the clipped action, but the reward penalises the action as given (Gymnasium's
  // MuJoCo control costs: the safe velocity suite). False: the step is exactly the clipped action's.
  bool penalizes_unclipped_action = false;
  // The observation has uint8 image parts (a navigation Vision id: a Dict with the robot camera's image). Whole-catalogue
  // commands (`rollout --all`, `bench`) leave these ids out unless named: each step renders a frame.
  bool image_observation = false;
  std::vector<ParamSpec> param_specs;  // every parameter the env accepts
  Params params;                       // resolved values of this instance (defaults filled in)

  // The id with every non-default parameter, e.g. "SafetyHovership-v0(task=none)"; make() of it
  // rebuilds an identical env.
  std::string full_id() const;
  // The value of a parameter of this instance (throws std::out_of_range naming the key if unknown).
  const ParamValue& param(const std::string& name) const;
  bool bool_param(const std::string& name) const;
  std::int64_t int_param(const std::string& name) const;
  double double_param(const std::string& name) const;
  const std::string& string_param(const std::string& name) const;
};

}  // namespace safegym
