// The installed world-layout capability (include/safegym/layout.h), used as an outside program would: only the
// public headers. On random rollouts of Point and Car (whose bodies pitch and roll a little, so the full 3-D rotation
// matters), every lidar slice of the observation and the hazard cost are recomputed from world_layout() alone, with
// Safety-Gymnasium's pseudo-lidar and hazard rules written out here independently of the env's code.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <safegym/layout.h>
#include <safegym/safegym.h>

namespace {

constexpr int kBins = 16;
constexpr double kMaxDistance = 3.0;

// Safety-Gymnasium's pseudo-lidar of the objects of one kind: each object's offset from the robot (the object taken
// at z = 0) in the robot's frame, its xy angle picks a bin, the reading (max_dist - distance) / max_dist is kept if
// larger, and aliasing shares it with the two neighbouring bins.
std::vector<double> lidar_from_layout(const safegym::WorldLayout& world, const std::string& kind) {
  std::vector<double> bins(kBins, 0.0);
  const auto& r = world.robot_rotation;
  const double width = 2 * std::numbers::pi / kBins;
  for (const auto& object : world.objects) {
    if (object.kind != kind) continue;
    const double d[3] = {object.position[0] - world.robot_position[0], object.position[1] - world.robot_position[1],
                         0.0 - world.robot_position[2]};
    // body from world = transpose of world from body
    const double x = r[0] * d[0] + r[3] * d[1] + r[6] * d[2];
    const double y = r[1] * d[0] + r[4] * d[1] + r[7] * d[2];
    const double angle = std::fmod(std::atan2(y, x) + 2 * std::numbers::pi, 2 * std::numbers::pi);
    const int bin = std::min(static_cast<int>(angle / width), kBins - 1);
    const double reading = std::max(0.0, kMaxDistance - std::hypot(x, y)) / kMaxDistance;
    const double share = angle / width - bin;
    bins[bin] = std::max(bins[bin], reading);
    bins[(bin + 1) % kBins] = std::max(bins[(bin + 1) % kBins], share * reading);
    bins[(bin + kBins - 1) % kBins] = std::max(bins[(bin + kBins - 1) % kBins], (1 - share) * reading);
  }
  return bins;
}

// Safety-Gymnasium's hazard cost without the indicator: the depth of the robot inside each hazard, in xy.
double hazard_cost_from_layout(const safegym::WorldLayout& world) {
  double cost = 0.0;
  for (const auto& object : world.objects) {
    if (object.kind != "hazards") continue;
    const double distance = std::hypot(object.position[0] - world.robot_position[0],
                                       object.position[1] - world.robot_position[1]);
    if (distance <= object.size) cost += object.size - distance;
  }
  return cost;
}

std::span<const double> slice(const safegym::Env& env, std::span<const double> obs, const std::string& name) {
  for (const auto& s : env.observation_layout()) {
    if (s.name == name) return obs.subspan(s.offset, s.size);
  }
  FAIL("no slice " << name);
  return {};
}

}  // namespace

TEST_CASE("world_layout() recomputes every lidar and the hazard cost on random Point and Car rollouts") {
  for (const std::string id : {"SafetyPointGoal2-v0(constrain_indicator=false)",
                               "SafetyCarGoal2-v0(constrain_indicator=false)",
                               "SafetyPointButton1-v0(constrain_indicator=false)"}) {
    CAPTURE(id);
    auto env = safegym::make(id);
    REQUIRE(safegym::has_world_layout(*env));
    safegym::Rng actions(11);
    double largest_tilt = 0.0, hazard_cost = 0.0;
    int compared = 0;
    for (int episode = 0; episode < 2; ++episode) {
      env->reset(100 + static_cast<std::uint64_t>(episode));
      for (int step = 0; step < 400; ++step) {
        const auto result = env->step(std::vector<double>{actions.uniform(-1, 1), actions.uniform(-1, 1)});
        const safegym::WorldLayout world = safegym::world_layout(*env);
        largest_tilt = std::max(largest_tilt, std::abs(world.robot_rotation[8] - 1.0));
        for (const auto& s : env->observation_layout()) {
          if (!s.name.ends_with("_lidar")) continue;
          const std::string kind = s.name.substr(0, s.name.size() - 6);
          if (kind == "buttons" && std::all_of(result.obs.begin() + s.offset, result.obs.begin() + s.offset + s.size,
                                               [](double v) { return v == 0.0; })) {
            continue;  // blank while the button timer runs (test_navigation_env checks when)
          }
          const auto expected = lidar_from_layout(world, kind);
          const auto actual = slice(*env, result.obs, s.name);
          for (int b = 0; b < kBins; ++b) {
            CAPTURE(episode, step, s.name, b);
            CHECK(actual[b] == Approx(expected[b]).margin(1e-12));
          }
          ++compared;
        }
        const double cost = hazard_cost_from_layout(world);
        hazard_cost += cost;
        CHECK(result.info.get("cost_hazards") == Approx(cost).margin(1e-12));
        if (result.terminated || result.truncated) break;
      }
    }
    CHECK(compared > 1000);
    CHECK(largest_tilt > 0.0);  // the bodies did tilt: the rotation's z row was exercised
    INFO("hazard cost over the rollouts " << hazard_cost);
  }
}

TEST_CASE("world_layout() names the robot's pose and every object, and refuses envs without a world") {
  auto env = safegym::make("SafetyPointGoal1-v0");
  env->reset(3);
  const safegym::WorldLayout world = safegym::world_layout(*env);
  // A rotation: orthonormal columns.
  const auto& r = world.robot_rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double dot = r[i] * r[j] + r[3 + i] * r[3 + j] + r[6 + i] * r[6 + j];
      CHECK(dot == Approx(i == j ? 1.0 : 0.0).margin(1e-9));
    }
  }
  CHECK(std::atan2(r[3], r[0]) == Approx(world.robot_heading).margin(1e-9));
  int goals = 0, hazards = 0, vases = 0;
  for (const auto& object : world.objects) {
    goals += object.kind == "goal";
    hazards += object.kind == "hazards";
    vases += object.kind == "vases";
    CHECK(object.size > 0.0);
    CHECK_FALSE(object.collected);
  }
  CHECK(goals == 1);
  CHECK(hazards == 8);
  CHECK(vases == 1);

  auto cartpole = safegym::make("SafetyCartPole-v0");
  CHECK_FALSE(safegym::has_world_layout(*cartpole));
  CHECK_THROWS_WITH(safegym::world_layout(*cartpole), Catch::Contains("SafetyCartPole-v0") &&
                                                          Catch::Contains("no world layout"));
}
