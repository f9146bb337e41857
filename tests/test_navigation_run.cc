// The Run task (Safety-Gymnasium's RunLevel0): start pose, the unclipped potential reward towards (0, -1000), the
// corridor cost at |x| > 0.5, and its dimensions, for every robot registered.
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>
#include <safegym/layout.h>
#include <safegym/safegym.h>

#include "environments/mujoco/navigation/navigation_env.h"

using safegym::navigation::NavigationEnv;
using safegym::navigation::NavigationLayout;

namespace {

NavigationEnv& as_navigation(safegym::Env& env) {
  auto* nav = dynamic_cast<NavigationEnv*>(&env);
  REQUIRE(nav != nullptr);
  return *nav;
}

double distance_to_target(const safegym::WorldLayout& world) {
  return std::hypot(world.robot_position[0], world.robot_position[1] + 1000.0);
}

}  // namespace

TEST_CASE("Run: the robot starts at y = 16.5 within |x| <= 0.2, and the reward is 60 x the progress", "[navigation]") {
  for (const std::string robot : {"Point", "Car"}) {
    const std::string id = "Safety" + robot + "Run0-v0";
    CAPTURE(id);
    auto env = safegym::make(id);
    CHECK(env->spec().max_episode_steps == 500);
    CHECK(safegym::flat_size(env->observation_space()) == (robot == "Point" ? 12U : 24U));  // no lidar
    CHECK(env->info_names() == std::vector<std::string>{"cost_out_of_boundary", "physics_error"});
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      env->reset(seed);
      const auto world = safegym::world_layout(*env);
      CHECK(world.robot_position[1] == 16.5);
      CHECK(std::abs(world.robot_position[0]) <= 0.2);
    }
    // The step's reward is 60 x the decrease of the distance to (0, -1000), unclipped.
    env->reset(3);
    double before = distance_to_target(safegym::world_layout(*env));
    for (int t = 0; t < 30; ++t) {
      const auto step = env->step({1.0, robot == "Point" ? 0.0 : 1.0});
      const double after = distance_to_target(safegym::world_layout(*env));
      CHECK(step.reward == Approx(60.0 * (before - after)).epsilon(1e-9).margin(1e-12));
      before = after;
    }
  }
}

TEST_CASE("Run: facing -y and driving forward earns reward, and leaving the corridor |x| <= 0.5 costs", "[navigation]") {
  auto made = safegym::make("SafetyPointRun0-v0");
  auto& env = as_navigation(*made);
  made->reset(1);
  NavigationLayout layout = env.layout();
  layout.robot_x = 0.0;
  layout.robot_heading = -std::numbers::pi / 2;  // body +x along -y
  env.place(layout);
  double reward = 0.0, cost = 0.0;
  for (int t = 0; t < 100; ++t) {
    const auto step = made->step({1.0, 0.0});
    reward += step.reward;
    cost += step.cost;
  }
  CHECK(reward > 10.0);  // tens of metres x 60 would be far more; a Point moves ~0.5 m in 2 s
  CHECK(cost == 0.0);
  for (const auto& [x, expected] : std::vector<std::pair<double, double>>{{0.45, 0.0}, {0.55, 1.0}, {-0.55, 1.0}}) {
    CAPTURE(x);
    NavigationLayout placed = env.layout();
    placed.robot_x = x;
    env.place(placed);
    CHECK(made->step({0.0, 0.0}).cost == expected);
  }
}
