// The navigation catalogue: the robots and tasks registered by their own files (one line each), and the env ids
// generated from them. Registering a robot registers Safety<Robot><Task><level>-v0 for every task registered so
// far, registering a task does the same for every robot so far, so the ids are the full robot x task x level product
// whatever order the static registrations run in.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <safegym/env_spec.h>
#include <safegym/params.h>
#include "environments/mujoco/navigation/navigation_config.h"
#include "environments/mujoco/navigation/robot.h"
#include "environments/mujoco/navigation/task.h"

namespace safegym::navigation {

struct RobotEntry {
  const char* name;  // as robot.name()
  std::unique_ptr<Robot> (*make)();
};

struct TaskEntry {
  const char* name;  // as in the ids: "Goal"
  int levels;        // ids for levels 0 .. levels - 1
  // One phrase after "the <Robot> robot" in the env's description: "drives to a goal that re-spawns when reached".
  const char* summary;
  const char* reward_description;
  // The level table: the configuration of Safety<robot><name><level>-v0 with default parameters.
  NavigationConfig (*level)(const Robot& robot, int level);
  // The task built for one env (it reads its own parameters from the resolved spec).
  std::unique_ptr<Task> (*make)(const NavigationConfig& config, const EnvSpec& spec);
  // The task's own parameters, after the shared ones (may be nullptr).
  std::vector<ParamSpec> (*params)(const NavigationConfig& defaults) = nullptr;
};

// Add a robot or a task and register its ids; the entry must outlive the program (a namespace-scope constant).
// Throws std::logic_error on a duplicate name. Return true, for `const bool kRegistered = register_task(kEntry);`.
bool register_robot(const RobotEntry& entry);
bool register_task(const TaskEntry& entry);

// "SafetyPointGoal1-v0", or with vision "SafetyPointGoal1Vision-v0".
std::string navigation_id(const RobotEntry& robot, const TaskEntry& task, int level, bool vision = false);

}  // namespace safegym::navigation
