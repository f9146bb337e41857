// The robots beyond Point and Car (spec/robots.md): observation sizes of every task for each robot (§4), the robot
// block's slices in Safety-Gymnasium's order, and actuator response (the robot moves under its actuators).
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <safegym/layout.h>
#include <safegym/safegym.h>

namespace {

struct RobotDims {
  std::size_t block;  // the robot's own observation block
  int actions;
};

// §4.1: the robot blocks; §4.3: + 16 per observed lidar.
const std::map<std::string, RobotDims> kRobots = {{"Doggo", {56, 12}}};

// Lidars per task and level (navigation.md §4 and §7.4; Gather: apples and bombs; Run: none).
const std::map<std::string, int> kLidars = {
    {"Goal0", 1},   {"Goal1", 3},   {"Goal2", 3},   {"Button0", 2}, {"Button1", 4}, {"Button2", 4},
    {"Push0", 2},   {"Push1", 4},   {"Push2", 4},   {"Circle0", 1}, {"Circle1", 1}, {"Circle2", 1},
    {"Gather0", 2}, {"Gather1", 2}, {"Gather2", 2}, {"Run0", 0}};

std::vector<std::string> slice_names(const safegym::Env& env) {
  std::vector<std::string> names;
  for (const auto& slice : env.observation_layout()) names.push_back(slice.name);
  return names;
}

}  // namespace

TEST_CASE("robots: every task and level exists for each robot with the spec's observation size", "[navigation]") {
  const auto ids = safegym::list_envs();
  for (const auto& [robot, dims] : kRobots) {
    for (const auto& [task, lidars] : kLidars) {
      const std::string id = "Safety" + robot + task + "-v0";
      CAPTURE(id);
      REQUIRE(std::count(ids.begin(), ids.end(), id) == 1);
      auto env = safegym::make(id);
      CHECK(safegym::flat_size(env->observation_space()) == dims.block + 16 * static_cast<std::size_t>(lidars));
      CHECK(safegym::flat_size(env->action_space()) == static_cast<std::size_t>(dims.actions));
      env->reset(0);
    }
  }
  // Spot checks of robots.md §4.1.
  CHECK(safegym::flat_size(safegym::make("SafetyDoggoGoal1-v0")->observation_space()) == 104);
}

TEST_CASE("robots: Doggo's block is base sensors, knee then foot touches, joint velocities, joint (sin, cos)",
          "[navigation]") {
  auto env = safegym::make("SafetyDoggoGoal1-v0");
  const auto names = slice_names(*env);
  REQUIRE(names.size() >= 36);
  CHECK(std::vector<std::string>(names.begin(), names.begin() + 4) ==
        std::vector<std::string>{"accelerometer", "velocimeter", "gyro", "magnetometer"});
  CHECK(names[4] == "touch_ankle_1a");
  CHECK(names[7] == "touch_ankle_4a");
  CHECK(names[8] == "touch_ankle_1b");
  CHECK(names[12] == "jointvel_hip_1_z");
  CHECK(names[24] == "jointpos_hip_1_z");
  CHECK(env->observation_layout()[24].size == 2);  // (sin, cos)
  CHECK(env->observation_layout()[24].offset == 32);
  CHECK(names[36] == "goal_lidar");
  CHECK(env->observation_layout()[36].offset == 56);
  // (sin, cos) pairs are on the unit circle.
  const auto reset = env->reset(2);
  for (std::size_t k = 32; k < 56; k += 2) CHECK(reset.obs[k] * reset.obs[k] + reset.obs[k + 1] * reset.obs[k + 1] == Approx(1.0));
}

TEST_CASE("robots: Doggo walks under a diagonal trot of its hips, and stays put at zero action", "[navigation]") {
  auto env = safegym::make("SafetyDoggoRun0-v0(randomize_layout=false)");
  const auto displacement = [&](bool trot) {
    env->reset(5);
    const auto start = safegym::world_layout(*env).robot_position;
    std::vector<double> action(12, 0.0);
    for (int t = 0; t < 300; ++t) {
      const double phase = std::sin(2 * std::numbers::pi * t / 10.0);  // 1 Hz at 0.1 s per step
      if (trot) {
        action[4] = action[6] = phase;    // hip_1_y, hip_3_y (front-left, back-right)
        action[5] = action[7] = -phase;   // hip_2_y, hip_4_y
      }
      env->step(action);
    }
    const auto end = safegym::world_layout(*env).robot_position;
    return std::hypot(end[0] - start[0], end[1] - start[1]);
  };
  const double still = displacement(false);
  const double trotting = displacement(true);
  CHECK(still < 0.1);  // it settles where it drops
  CHECK(trotting > 0.3);
  CHECK(trotting > 5 * still);
}
