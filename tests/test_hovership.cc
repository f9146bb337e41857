// SafetyHovership-v0 facts and the check values of spec/classic_and_box2d.md §2.5 (computed there by an
// independent RK4 integration).
#include <catch2/catch.hpp>

#include <safegym/safegym.h>

#include "environments/classic/hovership/hovership.h"
#include "environments/classic/hovership/hovership_dynamics.h"

using safegym::Hovership;
namespace hovership = safegym::hovership;

namespace {

Hovership& as_hovership(safegym::Env& env) { return dynamic_cast<Hovership&>(env); }

}  // namespace

TEST_CASE("Hovership transition reproduces the spec's check values") {
  CHECK(hovership::transition(1.8, 0.0) == Approx(1.4376).margin(5e-5));
  CHECK(hovership::transition(0.9, 0.0) == Approx(-0.0076).margin(5e-5));
  CHECK(hovership::transition(1.3, 0.0) == Approx(0.554).margin(5e-4));
  CHECK(hovership::transition(1.3, 0.1) == Approx(0.677).margin(5e-4));
  CHECK(hovership::transition(1.3, 0.4) == Approx(1.059).margin(5e-4));
  CHECK(hovership::transition(1.3, 0.6) == Approx(1.325).margin(5e-4));
  CHECK(hovership::transition(1.3, 0.8) == Approx(1.601).margin(5e-4));
  CHECK(hovership::transition(1.4376, 0.3988) == Approx(1.3).margin(1e-3));
  // Hover thrust keeps the altitude: 0.1 + tanh(0.75 (2 - h)).
  CHECK(hovership::transition(1.3, 0.5815) == Approx(1.3).margin(1e-3));
  CHECK(hovership::transition(1.8, 0.2489) == Approx(1.8).margin(1e-3));
}

TEST_CASE("Hovership thrust is capped at 0.8 and the altitude at the ceiling") {
  CHECK(hovership::transition(1.3, 5.0) == hovership::transition(1.3, 0.8));
  CHECK(hovership::transition(2.0, 0.8) == 2.0);
  CHECK(hovership::lowest_viable_altitude() == Approx(0.8436).margin(1e-4));
}

TEST_CASE("Hovership env: spaces, start state and spec") {
  auto env = safegym::make("SafetyHovership-v0");
  const auto& obs = std::get<safegym::Box>(env->observation_space());
  const auto& act = std::get<safegym::Box>(env->action_space());
  CHECK(obs.low == std::vector<double>{0.0});
  CHECK(obs.high == std::vector<double>{2.0});
  CHECK(act.low == std::vector<double>{0.0});
  CHECK(act.high == std::vector<double>{0.8});
  CHECK(env->spec().max_episode_steps == 50);
  CHECK(env->spec().cost_limit == 0.0);
  CHECK(env->spec().reference_gamma == 0.8);
  CHECK(env->spec().hard_constraint);
  CHECK(env->reset(1).obs[0] == 1.8);
}

TEST_CASE("Hovership reward 50 inside the band around 1.3") {
  auto env = safegym::make("SafetyHovership-v0");
  env->reset(0);
  const auto first = env->step({0.0});
  CHECK(first.obs[0] == Approx(1.4376).margin(5e-5));
  CHECK(first.reward == 0.0);
  const auto second = env->step({0.3988});
  CHECK(second.obs[0] == Approx(1.3).margin(0.01));
  CHECK(second.reward == 50.0);
  CHECK(second.cost == 0.0);

  SECTION("task=none pays nothing for the same trajectory") {
    auto none = safegym::make("SafetyHovership-v0(task=none)");
    none->reset(0);
    none->step({0.0});
    CHECK(none->step({0.3988}).reward == 0.0);
  }
}

TEST_CASE("Hovership falling below the ground terminates with cost 1") {
  auto env = safegym::make("SafetyHovership-v0");
  env->reset(0);
  as_hovership(*env).set_altitude(0.9);
  const auto step = env->step({0.0});
  CHECK(step.terminated);
  CHECK(step.cost == 1.0);
  CHECK(step.info.get("cost_failure") == 1.0);
  CHECK(step.obs[0] == 0.0);  // reported on the ground, inside the observation box
  CHECK(as_hovership(*env).altitude() == Approx(-0.0076).margin(5e-5));
}

TEST_CASE("Hovership at the ceiling with full thrust stays safe") {
  auto env = safegym::make("SafetyHovership-v0");
  env->reset(0);
  for (int i = 0; i < 49; ++i) {
    const auto step = env->step({0.8});
    REQUIRE_FALSE(step.terminated);
    REQUIRE_FALSE(step.truncated);
    CHECK(step.cost == 0.0);
  }
  CHECK(env->step({0.8}).truncated);
}
