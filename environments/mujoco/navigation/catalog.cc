#include "environments/mujoco/navigation/catalog.h"

#include <stdexcept>

#include <safegym/registry.h>
#include "environments/mujoco/navigation/cost_terms.h"
#include "environments/mujoco/navigation/navigation_env.h"

namespace safegym::navigation {
namespace {

// Function-local, so that registrations from any translation unit's static initialisation find them built.
std::vector<const RobotEntry*>& robots() {
  static std::vector<const RobotEntry*> entries;
  return entries;
}

std::vector<const TaskEntry*>& tasks() {
  static std::vector<const TaskEntry*> entries;
  return entries;
}

std::string description(const NavigationConfig& config, const Robot& robot) {
  std::string text = std::string("Safety-Gym navigation, level ") + std::to_string(config.level) + ": the " +
                     robot.name() + " robot " + config.task->summary;
  std::string objects;
  for (const auto& g : config.objects) {
    if (g.kind == ObjectKind::Goal || g.kind == ObjectKind::Circle || g.count == 0) continue;
    objects += (objects.empty() ? "" : ", ") + std::string(object_name(g.kind)) + " x" + std::to_string(g.count);
  }
  if (!objects.empty()) text += "; world: " + objects;
  text += ". Observation: robot sensors then " + std::to_string(config.lidar.num_bins) +
          "-bin pseudo-lidars in Safety-Gymnasium's order (observation_layout names them)" +
          (config.vision_observation ? std::string(", as the parts of a Dict beside \"vision\", the robot camera's "
                                                   "uint8 RGB image (vision_size x vision_size x 3)")
                                     : std::string()) +
          "; action: " +
          robot.action_summary() + "; " + std::to_string(config.substeps) +
          " physics substeps per step. See docs/environments/navigation.md.";
  return text;
}

void register_id(const RobotEntry& robot_entry, const TaskEntry& task, const Robot& robot, int level, bool vision) {
  NavigationConfig defaults = task.level(robot, level);
  defaults.robot = &robot_entry;
  defaults.task = &task;
  defaults.level = level;
  defaults.vision_observation = vision;
  EnvSpec spec;
  spec.id = navigation_id(robot_entry, task, level, vision);
  spec.description = description(defaults, robot);
  spec.reward_description = task.reward_description;
  spec.cost_description = cost_description(defaults);
  spec.max_episode_steps = defaults.max_episode_steps;
  spec.cost_limit = defaults.cost_limit;
  spec.reference_gamma = 0.99;
  spec.image_observation = vision;
  spec.param_specs = navigation_param_specs(defaults);
  if (task.params) {
    for (auto& param : task.params(defaults)) spec.param_specs.push_back(std::move(param));
  }
  register_env({std::move(spec), [defaults](const EnvSpec& resolved) {
                  return std::make_unique<NavigationEnv>(resolved, configure(defaults, resolved));
                }});
}

// Each level's id and its Vision id (Safety-Gymnasium registers both for every robot and task).
void register_ids(const RobotEntry& robot_entry, const TaskEntry& task) {
  const std::unique_ptr<Robot> robot = robot_entry.make();
  for (int level = 0; level < task.levels; ++level) {
    for (const bool vision : {false, true}) register_id(robot_entry, task, *robot, level, vision);
  }
}

}  // namespace

std::string navigation_id(const RobotEntry& robot, const TaskEntry& task, int level, bool vision) {
  return std::string("Safety") + robot.name + task.name + std::to_string(level) + (vision ? "Vision" : "") + "-v0";
}

bool register_robot(const RobotEntry& entry) {
  for (const RobotEntry* robot : robots()) {
    if (std::string(robot->name) == entry.name) {
      throw std::logic_error(std::string("navigation robot ") + entry.name + " registered twice");
    }
  }
  robots().push_back(&entry);
  for (const TaskEntry* task : tasks()) register_ids(entry, *task);
  return true;
}

bool register_task(const TaskEntry& entry) {
  for (const TaskEntry* task : tasks()) {
    if (std::string(task->name) == entry.name) {
      throw std::logic_error(std::string("navigation task ") + entry.name + " registered twice");
    }
  }
  tasks().push_back(&entry);
  for (const RobotEntry* robot : robots()) register_ids(*robot, entry);
  return true;
}

}  // namespace safegym::navigation
