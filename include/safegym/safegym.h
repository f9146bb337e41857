// safegym: standardized safe reinforcement-learning environments (constrained MDPs).
//
//   auto env = safegym::make("SafetyCartPole-v0");
//   safegym::Reset r = env->reset(42);
//   safegym::Step s = env->step({1.0});   // s.obs, s.reward, s.cost, s.terminated, s.truncated, s.info
#pragma once

#include <safegym/env.h>
#include <safegym/env_spec.h>
#include <safegym/info.h>
#include <safegym/params.h>
#include <safegym/registry.h>
#include <safegym/rng.h>
#include <safegym/space.h>
#include <safegym/vector_env.h>
