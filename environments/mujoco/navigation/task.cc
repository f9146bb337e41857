#include "environments/mujoco/navigation/task.h"

#include <stdexcept>

namespace safegym::navigation {

void RespawningGoalTask::bind(const World& world, const InfoIndex& info_index) {
  goal_ = &world.instance(ObjectKind::Goal);
  goal_size_ = world.group_of(*goal_).size;
  goal_met_info_ = info_index("goal_met");
}

void RespawningGoalTask::initialize_episode(World& world, Rng& draw) {
  if (!world.redraw(*goal_, draw)) {
    throw std::runtime_error("no goal position clear of the other objects in " + std::to_string(kLayoutTries) +
                             " tries; reduce the object counts or sizes");
  }
}

bool RespawningGoalTask::finish_step(World& world, Rng& rng, bool goal_met, std::span<double> info) {
  if (!goal_met) return false;
  info[goal_met_info_] = 1.0;
  world.refresh_layout_points();
  const bool no_room = !world.redraw(*goal_, rng);
  observe_reference(world);
  return no_room;
}

}  // namespace safegym::navigation
