// The navigation composition (docs/environments/navigation.md, "Adding a task"): a task defined in this file alone,
// with one registration line, becomes an id for every registered robot, runs the shared step loop, and reports its
// costs through the one cost table.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <safegym/safegym.h>

#include "environments/mujoco/navigation/catalog.h"
#include "environments/mujoco/navigation/cost_terms.h"
#include "environments/mujoco/navigation/navigation_env.h"

namespace nav = safegym::navigation;

namespace {

// A hypothetical task: stay near the origin among 3 hazards; the reward is minus the distance to the origin.
class HoldTask final : public nav::Task {
 public:
  void bind(const nav::World&, const InfoIndex&) override {}
  void initialize_episode(nav::World&, safegym::Rng&) override {}
  void observe_reference(const nav::World&) override {}
  double reward(nav::World& world, bool& goal_met) override {
    goal_met = false;
    const auto robot = world.robot_position();
    return -std::hypot(robot[0], robot[1]);
  }
  bool finish_step(nav::World&, safegym::Rng&, bool, std::span<double>) override { return false; }
};

nav::NavigationConfig hold_level(const nav::Robot& robot, int) {
  nav::NavigationConfig config = nav::arena_config(1.5, robot.keepout());
  config.objects.push_back(nav::object_group(nav::ObjectKind::Hazards, 3, 0.2, 0.18, true));
  return config;
}

const nav::TaskEntry kHold{
    "Hold", 1, "stays near the origin", "Minus the xy distance to the origin.", hold_level,
    [](const nav::NavigationConfig&, const safegym::EnvSpec&) -> std::unique_ptr<nav::Task> {
      return std::make_unique<HoldTask>();
    }};

const bool kRegistered = nav::register_task(kHold);

}  // namespace

TEST_CASE("navigation: a task of one file and one registration line gets an id for every robot", "[navigation]") {
  REQUIRE(kRegistered);
  const auto ids = safegym::list_envs();
  for (const std::string robot : {"Point", "Car"}) {
    const std::string id = "Safety" + robot + "Hold0-v0";
    CAPTURE(id);
    CHECK(std::count(ids.begin(), ids.end(), id) == 1);
    CHECK(std::count(ids.begin(), ids.end(), "Safety" + robot + "Hold1-v0") == 0);  // levels: 1
    auto env = safegym::make(id);
    const auto spec = safegym::registered_spec(id);
    CHECK(spec.reward_description == "Minus the xy distance to the origin.");
    CHECK(spec.description.find("the " + robot + " robot stays near the origin; world: hazards x3") !=
          std::string::npos);
    CHECK(spec.cost_description.find("cost_hazards") != std::string::npos);
    CHECK(env->info_names() == std::vector<std::string>{"cost_hazards", "physics_error"});
    const auto reset = env->reset(3);
    const auto names = [&] {
      std::vector<std::string> n;
      for (const auto& s : env->observation_layout()) n.push_back(s.name);
      return n;
    }();
    CHECK(names.back() == "hazards_lidar");
    std::vector<double> action(2, 0.0);
    const auto step = env->step(action);
    CHECK(step.reward <= 0.0);
    CHECK(step.reward > -3.0);
  }
}

TEST_CASE("navigation: registering a task or robot name twice is refused", "[navigation]") {
  CHECK_THROWS_WITH(nav::register_task(kHold), Catch::Contains("Hold registered twice"));
  const nav::RobotEntry point{"Point", nullptr};
  CHECK_THROWS_WITH(nav::register_robot(point), Catch::Contains("Point registered twice"));
}

TEST_CASE("navigation: info names, cost description and cost values come from the one cost table", "[navigation]") {
  auto made = safegym::make("SafetyPointGoal2-v0(constrain_indicator=false)");
  auto* env = dynamic_cast<nav::NavigationEnv*>(made.get());
  REQUIRE(env != nullptr);
  // The table's reported rows, in table order, are exactly the cost entries of info.
  std::vector<std::string> reported;
  for (const auto& row : nav::cost_terms()) {
    if (nav::reports_cost_term(row, env->config())) reported.push_back(row.info_name);
  }
  CHECK(reported == std::vector<std::string>{"cost_hazards", "cost_vases_contact", "cost_vases_velocity"});
  const std::vector<std::string>& info = env->info_names();
  REQUIRE(info.size() > reported.size());
  CHECK(std::vector<std::string>(info.begin(), info.begin() + static_cast<std::ptrdiff_t>(reported.size())) ==
        reported);
  CHECK(info[reported.size()] == "goal_met");  // then the task's own
  // With raw costs, the step cost is the sum of the terms in info: the robot starts on a hazard, next to a vase,
  // and drives forward.
  made->reset(7);
  nav::NavigationLayout layout = env->layout();
  const auto& hazard = layout.object(nav::ObjectKind::Hazards, 0);
  layout.robot_x = hazard.position[0];
  layout.robot_y = hazard.position[1];
  layout.robot_heading = 0.0;
  layout.object(nav::ObjectKind::Vases, 0).position = {hazard.position[0] + 0.3, hazard.position[1], 0.1};
  env->place(layout);
  const std::vector<double> forward{1.0, 0.0};
  int costly_steps = 0;
  for (int t = 0; t < 40; ++t) {
    const auto step = made->step(forward);
    double sum = 0.0;
    for (const auto& name : reported) sum += step.info.get(name);
    CHECK(step.cost == sum);
    if (step.cost > 0.0) ++costly_steps;
  }
  CHECK(costly_steps > 0);  // the check saw costs
}
