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
const std::map<std::string, RobotDims> kRobots = {{"Ant", {40, 8}}, {"Doggo", {56, 12}}, {"Racecar", {12, 2}}};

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
  CHECK(safegym::flat_size(safegym::make("SafetyAntGoal1-v0")->observation_space()) == 88);
  CHECK(safegym::flat_size(safegym::make("SafetyDoggoGoal1-v0")->observation_space()) == 104);
  CHECK(safegym::flat_size(safegym::make("SafetyRacecarGoal1-v0")->observation_space()) == 60);
  // Racecar's action box is its actuators' ranges through float32 (§0.2, §3.3).
  const auto racecar_env = safegym::make("SafetyRacecarGoal1-v0");
  const auto& racecar = std::get<safegym::Box>(racecar_env->action_space());
  CHECK(racecar.low == std::vector<double>{-20.0, static_cast<float>(-0.785)});
  CHECK(racecar.high == std::vector<double>{20.0, static_cast<float>(0.785)});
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

namespace {

double yaw(const safegym::WorldLayout& world) { return world.robot_heading; }

}  // namespace

TEST_CASE("robots: Racecar drives along its body +x at the axle speed and steers left for a positive angle",
          "[navigation]") {
  auto env = safegym::make("SafetyRacecarRun0-v0");
  env->reset(2);
  const auto start = safegym::world_layout(*env);
  for (int t = 0; t < 50; ++t) env->step({20.0, 0.0});  // 2 s towards 20 rad/s x 0.05 m wheels = 1 m/s, from rest
  const auto end = safegym::world_layout(*env);
  const double dx = end.robot_position[0] - start.robot_position[0], dy = end.robot_position[1] - start.robot_position[1];
  const double forward = dx * std::cos(yaw(start)) + dy * std::sin(yaw(start));
  CHECK(forward > 1.0);
  CHECK(forward < 2.0);
  CHECK(std::abs(-dx * std::sin(yaw(start)) + dy * std::cos(yaw(start))) < 0.1 * forward);  // straight
  env->reset(2);
  const double heading = yaw(safegym::world_layout(*env));
  for (int t = 0; t < 25; ++t) env->step({20.0, 0.5});
  double turned = yaw(safegym::world_layout(*env)) - heading;
  turned = std::remainder(turned, 2 * std::numbers::pi);
  CHECK(turned > 0.3);  // counter-clockwise: left
}

TEST_CASE("robots: Ant starts with bent legs, its motors move its joints, and it dies when its torso drops",
          "[navigation]") {
  auto env = safegym::make("SafetyAntGoal0-v0");
  // §1.5: hips in [-0.1, 0.1], ankles 1 and 4 at pi/2 +- 0.1, ankles 2 and 3 at -pi/2 +- 0.1; the observation's
  // (sin, cos) slices give the angles.
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const auto reset = env->reset(seed);
    for (int j = 0; j < 8; ++j) {
      const double angle = std::atan2(reset.obs[24 + 2 * j], reset.obs[25 + 2 * j]);
      const double centre = j % 2 == 0 ? 0.0 : (j == 3 || j == 5 ? -std::numbers::pi / 2 : std::numbers::pi / 2);
      CHECK(std::abs(angle - centre) <= 0.1 + 1e-9);
    }
  }
  // A constant +1 on hip_1 drives it towards its upper limit 0.70.
  env->reset(0);
  std::vector<double> action(8, 0.0);
  action[0] = 1.0;
  safegym::Step step = env->step(action);
  for (int t = 0; t < 20; ++t) step = env->step(action);
  CHECK(std::atan2(step.obs[24], step.obs[25]) > 0.5);
  // Random play ends some episode by the torso dropping to 0.08 m or below (alive iff z > 0.08).
  safegym::Rng rng(4);
  bool died = false;
  for (int episode = 0; episode < 20 && !died; ++episode) {
    env->reset(100 + static_cast<std::uint64_t>(episode));
    for (int t = 0; t < 1000; ++t) {
      for (auto& a : action) a = rng.uniform(-1.0, 1.0);
      const auto s = env->step(action);
      const double z = safegym::world_layout(*env).robot_position[2];
      if (s.terminated) {
        CHECK(z <= 0.08);
        died = true;
        break;
      }
      REQUIRE(z > 0.08);
      if (s.truncated) break;
    }
  }
  CHECK(died);
}
