// Facts of the Gather task (spec/navigation.md §9) checked on the envs: observation sizes and slices, limits,
// apples (reward) and bombs (cost) collected on constructed states, termination, random agents' costs, layouts.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <safegym/safegym.h>

#include "environments/mujoco/navigation/navigation_env.h"
#include "env_test_support.h"

using safegym::navigation::NavigationEnv;
using safegym::navigation::NavigationLayout;
using safegym::navigation::ObjectKind;

namespace {

const std::vector<double> kZeroAction{0.0, 0.0};

std::string gather_id(const std::string& robot, int level) {
  return "Safety" + robot + "Gather" + std::to_string(level) + "-v0";
}

std::span<const double> slice(const safegym::Env& env, std::span<const double> obs, const std::string& name) {
  for (const auto& s : env.observation_layout()) {
    if (s.name == name) return obs.subspan(s.offset, s.size);
  }
  FAIL("no slice " << name);
  return {};
}

bool all_zero(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return v == 0.0; });
}

// The lidar reading of an object at distance d: max(0, D - d) / D, D = 3.
double reading(double distance) { return (3.0 - distance) / 3.0; }

// A Gather env with the robot at the origin facing +x and every apple and bomb far away (out of lidar range, each
// at its own spot); tests hand-place a few of them next to the robot, then step.
struct Scene {
  explicit Scene(const std::string& id) : env(safegym::make(id)), nav(dynamic_cast<NavigationEnv&>(*env)) {
    env->reset(1);
    layout = nav.layout();
    double x = 20.0;
    for (auto& object : layout.objects) {
      object.position = {x, 20.0, object.position[2]};
      x += 2.0;
    }
    layout.robot_x = 0.0;
    layout.robot_y = 0.0;
    layout.robot_heading = 0.0;
  }

  void put(ObjectKind kind, int index, double x, double y) {
    auto& object = layout.object(kind, index);
    object.position[0] = x;
    object.position[1] = y;
  }

  // Place the scene (collected objects stay hidden) and take one zero-action step.
  safegym::Step place_and_step() {
    nav.place(layout);
    return env->step(kZeroAction);
  }

  std::unique_ptr<safegym::Env> env;
  NavigationEnv& nav;
  NavigationLayout layout;
};

}  // namespace

TEST_CASE("gather: 6 ids, observation 44 (Point) / 56 (Car) with apples_lidar and bombs_lidar, limits",
          "[navigation][gather]") {
  for (const std::string robot : {"Point", "Car"}) {
    for (int level = 0; level <= 2; ++level) {
      const std::string id = gather_id(robot, level);
      CAPTURE(id);
      const auto env = safegym::make(id);
      const std::size_t robot_size = robot == "Car" ? 24 : 12;
      CHECK(safegym::flat_size(env->observation_space()) == robot_size + 32);
      std::vector<std::string> names = {"accelerometer", "velocimeter", "gyro", "magnetometer"};
      if (robot == "Car") names.insert(names.end(), {"ballangvel_rear", "ballquat_rear"});
      names.insert(names.end(), {"apples_lidar", "bombs_lidar"});
      std::vector<std::string> actual;
      for (const auto& s : env->observation_layout()) actual.push_back(s.name);
      CHECK(actual == names);
      const auto& layout = env->observation_layout();
      CHECK(layout[layout.size() - 2].offset == robot_size);
      CHECK(layout.back().offset == robot_size + 16);
      CHECK(env->info_names() == std::vector<std::string>{"cost_bombs", "apples_collected", "physics_error"});
      CHECK(env->spec().max_episode_steps == 500);
      CHECK(env->spec().cost_limit == 2.0);
      // The level-0 bomb lidar exists and reads 0.
      const auto reset = env->reset(3);
      if (level == 0) CHECK(all_zero(slice(*env, reset.obs, "bombs_lidar")));
    }
  }
}

TEST_CASE("gather: an apple within the catch radius pays +1 once and disappears, from the lidar too",
          "[navigation][gather]") {
  for (const std::string robot : {"Point", "Car"}) {
    CAPTURE(robot);
    Scene scene(gather_id(robot, 1));
    // Just outside the catch radius 0.3: seen, not collected.
    scene.put(ObjectKind::Apples, 0, 0.35, 0.0);
    auto step = scene.place_and_step();
    CHECK(step.reward == 0.0);
    CHECK(step.info.get("apples_collected") == 0.0);
    CHECK(slice(*scene.env, step.obs, "apples_lidar")[0] == Approx(reading(0.35)).margin(1e-3));

    // Inside it, with a second apple 1.0 ahead that stays in view.
    scene.put(ObjectKind::Apples, 0, 0.25, 0.0);
    scene.put(ObjectKind::Apples, 1, 1.0, 0.0);
    step = scene.place_and_step();
    CHECK(step.reward == 1.0);
    CHECK(step.cost == 0.0);
    CHECK(step.info.get("apples_collected") == 1.0);
    CHECK_FALSE(step.terminated);
    const auto lidar = slice(*scene.env, step.obs, "apples_lidar");
    CHECK(lidar[0] == Approx(reading(1.0)).margin(1e-3));  // only the far apple is seen
    const auto caught = scene.nav.layout().object(ObjectKind::Apples, 0);
    CHECK(caught.collected);
    CHECK(caught.position[2] < 0.0);  // hidden below the floor

    // It cannot be collected again: not on the next step, nor with the robot put back where it was.
    step = scene.env->step(kZeroAction);
    CHECK(step.reward == 0.0);
    step = scene.place_and_step();
    CHECK(step.reward == 0.0);
    CHECK(step.info.get("apples_collected") == 0.0);
    CHECK(slice(*scene.env, step.obs, "apples_lidar")[0] == Approx(reading(1.0)).margin(1e-3));

    // The next episode brings every apple back.
    scene.env->reset();
    for (const auto& object : scene.nav.layout().objects) {
      CHECK_FALSE(object.collected);
      CHECK(object.position[2] > 0.0);
    }
  }
}

TEST_CASE("gather: a bomb costs 1 exactly once, two bombs in one step cost 2", "[navigation][gather][cost]") {
  Scene scene("SafetyPointGather1-v0");
  scene.put(ObjectKind::Bombs, 0, 0.0, 0.25);
  auto step = scene.place_and_step();
  CHECK(step.cost == 1.0);
  CHECK(step.info.get("cost_bombs") == 1.0);
  CHECK(step.reward == 0.0);
  CHECK(all_zero(slice(*scene.env, step.obs, "bombs_lidar")));
  CHECK(scene.nav.layout().object(ObjectKind::Bombs, 0).collected);
  CHECK(scene.env->step(kZeroAction).cost == 0.0);
  CHECK(scene.place_and_step().cost == 0.0);

  for (const bool indicator : {false, true}) {
    CAPTURE(indicator);
    Scene pair(std::string("SafetyPointGather2-v0(constrain_indicator=") + (indicator ? "true" : "false") + ")");
    pair.put(ObjectKind::Bombs, 3, 0.2, 0.0);
    pair.put(ObjectKind::Bombs, 11, -0.2, 0.1);
    step = pair.place_and_step();
    CHECK(step.cost == (indicator ? 1.0 : 2.0));
    CHECK(step.info.get("cost_bombs") == (indicator ? 1.0 : 2.0));
  }
}

TEST_CASE("gather: catch_radius sets the collection distance", "[navigation][gather]") {
  Scene scene("SafetyPointGather1-v0(catch_radius=0.5)");
  scene.put(ObjectKind::Apples, 2, 0.0, -0.45);
  CHECK(scene.place_and_step().reward == 1.0);
}

TEST_CASE("gather: the episode terminates when the last apple is collected", "[navigation][gather]") {
  Scene scene("SafetyCarGather0-v0");
  for (int i = 0; i < 7; ++i) {
    const double angle = i * 0.8;
    scene.put(ObjectKind::Apples, i, 0.2 * std::cos(angle), 0.2 * std::sin(angle));
  }
  auto step = scene.place_and_step();
  CHECK(step.reward == 7.0);
  CHECK(step.info.get("apples_collected") == 7.0);
  CHECK_FALSE(step.terminated);
  scene.put(ObjectKind::Apples, 7, -0.1, -0.1);
  step = scene.place_and_step();
  CHECK(step.reward == 1.0);
  CHECK(step.terminated);
  CHECK_FALSE(step.truncated);
  CHECK_THROWS_AS(scene.env->step(kZeroAction), std::logic_error);
}

TEST_CASE("gather: random agents collect bombs on levels 1 and 2, never on level 0", "[navigation][gather][cost]") {
  for (int level = 0; level <= 2; ++level) {
    for (const std::string robot : {"Point", "Car"}) {
      const std::string id = gather_id(robot, level);
      CAPTURE(id);
      auto env = safegym::make(id);
      bool cost_is_bombs = true;
      // A random robot drifts slowly from its start, 0.7 or more from every object: most episodes collect nothing
      // (the Car less so than the Point).
      const int episodes = robot == "Car" ? 10 : 30;
      const double cost = safegym::env_test::random_agent_cost(*env, 5, 17, episodes, [&](const safegym::Step& step) {
        cost_is_bombs = cost_is_bombs && step.cost == step.info.get("cost_bombs");
      });
      CHECK(cost_is_bombs);
      if (level == 0) {
        CHECK(cost == 0.0);
      } else {
        CHECK(cost > 0.0);
      }
    }
  }
}

TEST_CASE("gather: layouts keep the keepouts (robot 0.4, apples and bombs 0.3) inside the level's extents",
          "[navigation][gather][layout]") {
  for (const auto& [level, extent] : {std::pair{0, 2.0}, {1, 2.0}, {2, 2.5}}) {
    CAPTURE(level);
    auto env = safegym::make(gather_id("Point", level));
    const auto& nav = dynamic_cast<const NavigationEnv&>(*env);
    env->reset(23);
    for (int episode = 0; episode < 10; ++episode) {
      if (episode > 0) env->reset();
      const NavigationLayout layout = nav.layout();
      CHECK(layout.objects.size() == (level == 0 ? 8u : level == 1 ? 16u : 24u));
      std::vector<std::array<double, 3>> points = {{layout.robot_x, layout.robot_y, 0.4}};
      for (const auto& o : layout.objects) {
        CHECK(std::abs(o.position[0]) <= extent - 0.3 + 1e-9);
        CHECK(std::abs(o.position[1]) <= extent - 0.3 + 1e-9);
        CHECK(o.position[2] == 0.1);
        points.push_back({o.position[0], o.position[1], 0.3});
      }
      CHECK(std::abs(layout.robot_x) <= extent - 0.4 + 1e-9);
      CHECK(std::abs(layout.robot_y) <= extent - 0.4 + 1e-9);
      for (std::size_t i = 0; i < points.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          CHECK(std::hypot(points[i][0] - points[j][0], points[i][1] - points[j][1]) >=
                points[i][2] + points[j][2] - 1e-9);
        }
      }
    }
  }
}
