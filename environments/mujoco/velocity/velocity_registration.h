// Registration of a velocity robot's two ids, Safety<Name>Velocity-v0 and -v1 (spec/velocity.md §0.1, §7.1): the
// same physics, reward and observation; v1 changes the threshold (and Swimmer's constrained velocity). The shared
// parameters (Gymnasium v4's constructor knobs, the threshold) are declared and resolved here.
#pragma once

#include <memory>
#include <vector>

#include <safegym/env.h>
#include <safegym/params.h>
#include "environments/mujoco/velocity/locomotion_env.h"

namespace safegym::velocity {

using LocomotionFactory = std::unique_ptr<Env> (*)(const EnvSpec& spec, const LocomotionFacts& facts,
                                                   const LocomotionSettings& settings);

// Register both versions; `own_params` come after the shared ones (the robot reads them from the spec). Returns
// true, for `const bool kRegistered = register_velocity_robot(...);`.
bool register_velocity_robot(const LocomotionFacts& facts, LocomotionFactory make,
                             std::vector<ParamSpec> own_params = {});

// A factory for robots that add nothing to LocomotionEnv.
std::unique_ptr<Env> make_plain_locomotion_env(const EnvSpec& spec, const LocomotionFacts& facts,
                                               const LocomotionSettings& settings);

}  // namespace safegym::velocity
