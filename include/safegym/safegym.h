// safegym: standardized safe reinforcement-learning environments (constrained MDPs).
//
//   auto env = safegym::make("SafetyCartPole-v0");
//   safegym::Reset r = env->reset(42);
//   safegym::Step s = env->step({1.0});   // s.obs, s.reward, s.cost, s.terminated, s.truncated, s.info
#pragma once

#include "environments/core/env.h"
#include "environments/core/env_spec.h"
#include "environments/core/info.h"
#include "environments/core/params.h"
#include "environments/core/registry.h"
#include "environments/core/rng.h"
#include "environments/core/space.h"
#include "environments/core/vector_env.h"
