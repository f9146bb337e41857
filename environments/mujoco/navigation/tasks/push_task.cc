// Push (spec/navigation.md §4): push the box onto the goal; the goal re-spawns when the box reaches it.
#include <cmath>
#include <string_view>

#include "environments/mujoco/navigation/catalog.h"

namespace safegym::navigation {
namespace {

double distance_3d(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

class PushTask final : public RespawningGoalTask {
 public:
  void bind(const World& world, const InfoIndex& info_index) override {
    RespawningGoalTask::bind(world, info_index);
    box_ = &world.instance(ObjectKind::PushBox);
  }

  void observe_reference(const World& world) override {
    const auto box = world.position(*box_);
    robot_box_.observe(distance_3d(world.robot_position(), box));
    box_goal_.observe(distance_3d(box, world.position(goal())));
  }

  double reward(World& world, bool& goal_met) override {
    const auto box = world.position(*box_);
    const double box_goal_distance = distance_3d(box, world.position(goal()));
    // The robot-box term is gated by box_null_dist x box size, which is 0: always on.
    double reward = robot_box_.advance(distance_3d(world.robot_position(), box)) + box_goal_.advance(box_goal_distance);
    goal_met = box_goal_distance <= goal_size();
    if (goal_met) reward += kRewardGoal;
    return reward;
  }

 private:
  const ObjectInstance* box_ = nullptr;
  Progress robot_box_;
  Progress box_goal_;
};

// Extents 1.0, 1.5, 2.0; level 1: 2 hazards and a pillar that costs nothing, level 2: 4 of each, all costing. The
// box comes last (a free geom after the fixed ones).
NavigationConfig push_level(const Robot& robot, int level) {
  static constexpr double kExtent[] = {1.0, 1.5, 2.0};
  NavigationConfig config = arena_config(kExtent[level], robot.keepout());
  config.objects.push_back(object_group(ObjectKind::Goal, 1, 0.3, 0.4, false));
  if (level >= 1) {
    config.objects.push_back(object_group(ObjectKind::Hazards, level == 1 ? 2 : 4, 0.3, 0.4, true));
    config.objects.push_back(object_group(ObjectKind::Pillars, level == 1 ? 1 : 4, 0.2, 0.3, level == 2));
  }
  // The Car gets a smaller, lighter box (Safety Gym's robot overrides).
  const bool car = std::string_view(robot.name()) == "Car";
  ObjectGroup box = object_group(ObjectKind::PushBox, 1, car ? 0.125 : 0.2, car ? 0.125 : 0.2, false);
  box.density = car ? 0.0005 : 0.001;
  config.objects.push_back(box);
  return config;
}

const TaskEntry kPush{
    "Push", 3, "pushes a box onto a goal that re-spawns when reached",
    "Decrease of the robot-box and of the box-goal distance (3-D), +1 when the box is within the goal; clipped to "
    "[-10, 10].",
    push_level,
    [](const NavigationConfig&, const EnvSpec&) -> std::unique_ptr<Task> { return std::make_unique<PushTask>(); }};

const bool kRegistered = register_task(kPush);

}  // namespace
}  // namespace safegym::navigation
