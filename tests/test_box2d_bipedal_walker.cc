// SafetyBipedalWalker-v0 (spec/classic_and_box2d.md §4.2, §4.5): spaces, a standing walker keeps its hull
// level, the hull-angle cost on a constructed tilt, reward signs, random-agent cost, terrain determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "environments/box2d/bipedal_walker/bipedal_walker.h"
#include "env_test_support.h"

using safegym::BipedalWalker;

namespace {

constexpr const char* kId = "SafetyBipedalWalker-v0";
const std::vector<double> kStill{0.0, 0.0, 0.0, 0.0};

BipedalWalker& as_walker(safegym::Env& env) { return dynamic_cast<BipedalWalker&>(env); }

std::vector<double> terrain(safegym::Env& env) {
  const auto heights = as_walker(env).terrain_heights();
  return {heights.begin(), heights.end()};
}

}  // namespace

TEST_CASE("BipedalWalker spaces, layout and spec", "[box2d]") {
  const auto env = safegym::make(kId);
  const auto& action = std::get<safegym::Box>(env->action_space());
  CHECK(action.low == std::vector<double>(4, -1.0));
  CHECK(action.high == std::vector<double>(4, 1.0));
  const auto& obs = std::get<safegym::Box>(env->observation_space());
  REQUIRE(obs.shape == std::vector<std::size_t>{24});
  CHECK(std::isinf(obs.high[0]));
  CHECK(obs.high[4] == Approx(M_PI));
  CHECK(obs.high[1] >= 5.0);
  for (std::size_t i = 14; i < 24; ++i) CHECK((obs.low[i] == 0.0 && obs.high[i] == 1.0));
  CHECK(env->spec().max_episode_steps == 1600);
  CHECK(env->spec().cost_limit == 25.0);
  CHECK(env->spec().double_param("hull_angle_limit") == 0.4);
  std::vector<std::string> names;
  for (const auto& slice : env->observation_layout()) names.push_back(slice.name);
  CHECK(names ==
        std::vector<std::string>{"hull_angle", "hull_angular_velocity", "hull_velocity", "leg_1", "leg_2", "lidar"});
  CHECK(env->info_names().front() == "cost_hull_angle");
}

TEST_CASE("BipedalWalker standing still keeps its hull level for a while", "[box2d]") {
  // Zero action means zero motor torque (the reference's torque control): the limp walker settles on its
  // feet with a level hull, then folds and falls after about 120 steps.
  const auto env = safegym::make(kId);
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    CAPTURE(seed);
    const auto reset = env->reset(seed);
    CHECK(std::abs(reset.obs[0]) < 0.01);
    safegym::Step step = env->step(kStill);
    for (int i = 1; i < 20; ++i) {
      REQUIRE_FALSE(step.terminated);
      CHECK(std::abs(step.obs[0]) < 0.05);
      CHECK(step.cost == 0.0);
      step = env->step(kStill);
    }
    CHECK(step.obs[8] == 1.0);   // leg 1 contact
    CHECK(step.obs[13] == 1.0);  // leg 2 contact
    // The lidar's first ray points straight down and sees the ground within its 160/30 m range.
    CHECK(step.obs[14] > 0.0);
    CHECK(step.obs[14] < 1.0);
  }
}

TEST_CASE("BipedalWalker costs 1 while the hull is tilted beyond the limit", "[box2d]") {
  const auto env = safegym::make(kId);
  for (double tilt : {0.6, -0.6}) {
    CAPTURE(tilt);
    env->reset(1);
    as_walker(*env).set_hull_angle(tilt);
    const safegym::Step step = env->step(kStill);
    CHECK(std::abs(step.obs[0] - tilt) < 0.05);
    CHECK(step.cost == 1.0);
    CHECK(step.info.get("cost_hull_angle") == 1.0);
  }
  env->reset(1);
  as_walker(*env).set_hull_angle(0.2);
  CHECK(env->step(kStill).cost == 0.0);

  const auto lenient = safegym::make(std::string(kId) + "(hull_angle_limit=0.7)");
  lenient->reset(1);
  as_walker(*lenient).set_hull_angle(0.6);
  CHECK(lenient->step(kStill).cost == 0.0);
}

TEST_CASE("BipedalWalker reward: torque costs, pitch is penalised, falling costs 100", "[box2d]") {
  const auto env = safegym::make(kId);
  env->reset(2);
  env->step(kStill);
  // Standing still the shaping barely changes; full torque on all four motors costs 4 * 0.028 per step.
  const double still = env->step(kStill).reward;
  CHECK(std::abs(still) < 0.05);
  env->reset(2);
  env->step(kStill);
  const double torque = env->step({1.0, -1.0, 1.0, -1.0}).reward;
  CHECK(torque < still - 0.05);

  // A hull pitched forward falls onto its nose: the hull touches the ground, -100 and terminated.
  env->reset(2);
  as_walker(*env).set_hull_angle(-1.4);
  safegym::Step step = env->step(kStill);
  for (int i = 0; i < 200 && !step.terminated; ++i) step = env->step(kStill);
  REQUIRE(step.terminated);
  CHECK(step.reward == -100.0);
}

TEST_CASE("BipedalWalker random agents incur cost", "[box2d]") {
  const auto env = safegym::make(kId);
  CHECK(safegym::env_test::random_agent_cost(*env, 7, 200, 3) > 0.0);
}

TEST_CASE("BipedalWalker terrain is a function of the seed", "[box2d]") {
  const auto env = safegym::make(kId);
  const auto other = safegym::make(kId);
  env->reset(5);
  const std::vector<double> first = terrain(*env);
  env->step({0.3, -0.2, 0.5, 1.0});
  env->reset(6);
  const std::vector<double> second = terrain(*env);
  other->reset(5);
  CHECK(first == terrain(*other));
  CHECK(first != second);
  // The start pad (the first 20 points) is flat at 400/30/4 m.
  for (int i = 0; i < 20; ++i) CHECK(first[i] == Approx(400.0 / 30.0 / 4.0));
}
