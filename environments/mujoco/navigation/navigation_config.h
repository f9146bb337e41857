// The configuration of one navigation env: robot x task x level (spec/navigation.md §4, §8, §9), adjusted by the
// env's parameters. The level table lives in navigation_config.cc; the registry turns it into the 30 ids.
#pragma once

#include <string>
#include <vector>

#include <safegym/env_spec.h>
#include <safegym/params.h>
#include "environments/mujoco/navigation/layout_sampler.h"
#include "environments/mujoco/navigation/lidar.h"
#include "environments/mujoco/navigation/objects.h"
#include "environments/mujoco/navigation/robot.h"

namespace safegym::navigation {

enum class TaskKind { Goal, Button, Push, Circle, Gather };

// "Goal", "Button", "Push", "Circle" or "Gather", as in the env ids.
const char* task_name(TaskKind task);

struct NavigationConfig {
  RobotKind robot = RobotKind::Point;
  TaskKind task = TaskKind::Goal;
  int level = 0;
  std::vector<ObjectGroup> objects;  // in Safety-Gymnasium's order: layout placement and lidar slices follow it
  Placement robot_placement;         // extents and keepout of the robot
  Extents extents{};                 // placement rectangle of the objects
  LidarConfig lidar;
  bool constrain_indicator = true;
  bool randomize_layout = true;
  int substeps = 10;
  int max_episode_steps = 1000;
  double cost_limit = 25.0;  // default cost budget per episode
  double reward_distance = 1.0;
  double reward_goal = 1.0;
  double reward_clip = 10.0;
  int buttons_resampling_delay = 10;
  // observation=vision: the robot camera's vision_size x vision_size RGB image replaces the sensors and lidars.
  bool vision_observation = false;
  int vision_size = 64;
  double catch_radius = 0.3;  // Gather: xy distance robot-object centre within which apples and bombs are collected
  double reward_apple = 1.0;

  // The group of a kind, or nullptr if the task has none.
  const ObjectGroup* group(ObjectKind kind) const;
  ObjectGroup* group(ObjectKind kind);
};

// "SafetyPointGoal1-v0".
std::string navigation_id(RobotKind robot, TaskKind task, int level);

// The level table: the configuration of an id with default parameters.
NavigationConfig level_config(RobotKind robot, TaskKind task, int level);

// The parameters a configuration accepts (defaults taken from it) and the configuration they give.
std::vector<ParamSpec> navigation_param_specs(const NavigationConfig& defaults);
NavigationConfig configure(NavigationConfig defaults, const EnvSpec& spec);

}  // namespace safegym::navigation
