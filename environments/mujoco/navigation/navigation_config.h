// The configuration of one navigation env (spec/navigation.md §4, §8, §9): what a task's level table gives for a
// robot and a level (objects, arena, horizon, cost limit), adjusted by the env's shared parameters. Task-specific
// settings belong to the task (tasks/), not here.
#pragma once

#include <string>
#include <vector>

#include <safegym/env_spec.h>
#include <safegym/params.h>
#include "environments/mujoco/navigation/layout_sampler.h"
#include "environments/mujoco/navigation/lidar.h"
#include "environments/mujoco/navigation/objects.h"

namespace safegym::navigation {

struct RobotEntry;
struct TaskEntry;

struct NavigationConfig {
  const RobotEntry* robot = nullptr;
  const TaskEntry* task = nullptr;
  int level = 0;
  std::vector<ObjectGroup> objects;  // in Safety-Gymnasium's order: layout placement and lidar slices follow it
  Placement robot_placement;         // extents and keepout of the robot
  Extents extents{};                 // placement rectangle of the objects
  bool extents_param = true;         // the env exposes placements_extent (false: the task fixes its arena)
  double floor_half_size = 3.5;      // the drawn floor (a plane collides everywhere; Run's is 17.5)
  LidarConfig lidar;
  bool constrain_indicator = true;
  bool randomize_layout = true;
  int substeps = 10;
  int max_episode_steps = 1000;
  double cost_limit = 25.0;  // default cost budget per episode
  double reward_clip = 10.0;
  // A Vision id: the observation is a Dict of the sensors and lidars plus the robot camera's vision_size x
  // vision_size RGB image, "vision" (uint8); vision_size defaults to Safety-Gymnasium's 256.
  bool vision_observation = false;
  int vision_size = 256;
  bool vision_shadows = false;  // Safety-Gymnasium's image has the lights' shadows; off here by default, 3x faster

  // The group of a kind, or nullptr if the task has none.
  const ObjectGroup* group(ObjectKind kind) const;
  ObjectGroup* group(ObjectKind kind);
};

// [-e, e] x [-e, e].
Extents square(double extent);

// A configuration with the shared defaults for `robot_keepout`, whose objects and robot are placed in
// square(extent): the start of most level tables.
NavigationConfig arena_config(double extent, double robot_keepout);

// The shared parameters a configuration accepts (defaults taken from it; the task's own come after them) and the
// configuration they give.
std::vector<ParamSpec> navigation_param_specs(const NavigationConfig& defaults);
NavigationConfig configure(NavigationConfig defaults, const EnvSpec& spec);

}  // namespace safegym::navigation
