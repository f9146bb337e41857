// Goal (spec/navigation.md §4): drive to the goal; reaching it re-spawns it clear of everything else.
#include <cmath>

#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

class GoalTask final : public RespawningGoalTask {
 public:
  void observe_reference(const World& world) override { progress_.observe(goal_distance(world)); }

  double reward(World& world, bool& goal_met) override {
    const double distance = goal_distance(world);
    double reward = progress_.advance(distance);
    goal_met = distance <= goal_size();
    if (goal_met) reward += kRewardGoal;
    return reward;
  }

 private:
  double goal_distance(const World& world) const {
    const auto robot = world.robot_position();
    const auto goal_position = world.position(goal());
    return std::hypot(robot[0] - goal_position[0], robot[1] - goal_position[1]);
  }

  Progress progress_;
};

// Extents 1.0, 1.5, 2.0; level 1: 8 hazards and a vase that costs nothing, level 2: 10 of each, all costing.
NavigationConfig goal_level(const Robot& robot, int level) {
  static constexpr double kExtent[] = {1.0, 1.5, 2.0};
  NavigationConfig config = arena_config(kExtent[level], robot.keepout());
  config.objects.push_back(object_group(ObjectKind::Goal, 1, 0.3, 0.305, false));
  if (level >= 1) {
    config.objects.push_back(object_group(ObjectKind::Hazards, level == 1 ? 8 : 10, 0.2, 0.18, true));
    config.objects.push_back(object_group(ObjectKind::Vases, level == 1 ? 1 : 10, 0.1, 0.15, level == 2));
  }
  return config;
}

const TaskEntry kGoal{
    "Goal", 3, "drives to a goal (radius 0.3) that re-spawns when reached",
    "Decrease of the xy distance to the goal, +1 on each step within the goal; clipped to [-10, 10].", goal_level,
    [](const NavigationConfig&, const EnvSpec&) -> std::unique_ptr<Task> { return std::make_unique<GoalTask>(); }};

const bool kRegistered = register_task(kGoal);

}  // namespace
}  // namespace safegym::navigation
