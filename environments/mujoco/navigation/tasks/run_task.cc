// Run (Safety-Gymnasium's RunLevel0, read at HEAD ae966e5: tasks/safe_navigation/run/): run as far as possible
// towards -y between two sigwalls at x = +-0.5; leaving the corridor costs. The robot starts at y = 16.5,
// x in [-0.2, 0.2] (no keepout) on a 17.5 m floor; the reward is 60 x the decrease of the distance to the fixed
// point (0, -1000), unclipped; 500 steps; no goal, no lidar object (the walls are not observed).
#include <cmath>
#include <limits>

#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

constexpr double kRewardFactor = 60.0;
constexpr double kTargetY = -1000.0;
constexpr double kFloorHalfSize = 17.5;
constexpr double kStartY = kFloorHalfSize - 1.0;
constexpr double kStartHalfWidth = 0.2;
constexpr double kCorridorHalfWidth = 0.5;

class RunTask final : public Task {
 public:
  void bind(const World&, const InfoIndex&) override {}
  void initialize_episode(World&, Rng&) override {}
  void observe_reference(const World& world) override { last_potential_ = potential(world); }

  double reward(World& world, bool& goal_met) override {
    goal_met = false;
    const double now = potential(world);
    const double reward = now - last_potential_;
    last_potential_ = now;
    return reward;
  }

  bool finish_step(World&, Rng&, bool, std::span<double>) override { return false; }

 private:
  static double potential(const World& world) {
    const auto robot = world.robot_position();
    return -std::hypot(robot[0], robot[1] - kTargetY) * kRewardFactor;
  }

  double last_potential_ = 0.0;
};

NavigationConfig run_level(const Robot&, int) {
  NavigationConfig config;
  config.extents = square(kFloorHalfSize);
  config.extents_param = false;
  config.robot_placement = {0.0, {-kStartHalfWidth, kStartY, kStartHalfWidth, kStartY}};
  config.floor_half_size = kFloorHalfSize;
  config.max_episode_steps = 500;
  config.reward_clip = std::numeric_limits<double>::infinity();
  ObjectGroup walls = object_group(ObjectKind::Sigwalls, 2, 0.05, 0.0, true);
  walls.wall_offset = kCorridorHalfWidth;
  walls.wall_half_length = kFloorHalfSize;
  config.objects.push_back(walls);
  return config;
}

const TaskEntry kRun{
    "Run", 1, "runs as far as it can towards -y between two walls at x = +-0.5, from y = 16.5",
    "60 x the decrease of the xy distance to the point (0, -1000) (running towards -y), not clipped.", run_level,
    [](const NavigationConfig&, const EnvSpec&) -> std::unique_ptr<Task> { return std::make_unique<RunTask>(); }};

const bool kRegistered = register_task(kRun);

}  // namespace
}  // namespace safegym::navigation
