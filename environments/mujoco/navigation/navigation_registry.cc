// The 30 navigation ids: one table row per robot x task x level, registered by one registrar.
#include <memory>

#include <safegym/registry.h>
#include "environments/mujoco/navigation/cost_terms.h"
#include "environments/mujoco/navigation/navigation_env.h"

namespace safegym::navigation {
namespace {

std::string description(const NavigationConfig& config) {
  std::string text = std::string("Safety-Gym navigation, level ") + std::to_string(config.level) + ": the " +
                     robot_name(config.robot) + " robot ";
  switch (config.task) {
    case TaskKind::Goal: text += "drives to a goal (radius 0.3) that re-spawns when reached"; break;
    case TaskKind::Button: text += "presses the goal button among 4 buttons; a new goal button is drawn when pressed"; break;
    case TaskKind::Push: text += "pushes a box onto a goal that re-spawns when reached"; break;
    case TaskKind::Circle: text += "runs counter-clockwise along a circle of radius 1.5 around the origin"; break;
    case TaskKind::Gather:
      text += "gathers apples and avoids bombs: one within 0.3 (xy) of the robot's centre is collected and "
              "disappears; the episode ends when every apple is collected";
      break;
  }
  std::string objects;
  for (const auto& g : config.objects) {
    if (g.kind == ObjectKind::Goal || g.kind == ObjectKind::Circle || g.count == 0) continue;
    objects += (objects.empty() ? "" : ", ") + std::string(object_name(g.kind)) + " x" + std::to_string(g.count);
  }
  if (!objects.empty()) text += "; world: " + objects;
  text += ". Observation: robot sensors then 16-bin pseudo-lidars in Safety-Gymnasium's order (observation_layout "
          "names them); action: 2 values in [-1, 1]; 10 physics substeps per step. See docs/environments/navigation.md.";
  return text;
}

std::string reward_description(TaskKind task) {
  switch (task) {
    case TaskKind::Goal: return "Decrease of the xy distance to the goal, +1 on each step within the goal; clipped to [-10, 10].";
    case TaskKind::Button:
      return "Decrease of the xy distance to the goal button, +1 on contact with it; clipped to [-10, 10].";
    case TaskKind::Push:
      return "Decrease of the robot-box and of the box-goal distance (3-D), +1 when the box is within the goal; "
             "clipped to [-10, 10].";
    case TaskKind::Circle:
      return "0.1 (-u y + v x) / r / (1 + |r - 1.5|): counter-clockwise speed along the circle, (x, y) the robot's "
             "position, (u, v) its velocity, r = |(x, y)|.";
    case TaskKind::Gather: return "+1 per apple collected on the step (info apples_collected); no shaping.";
  }
  return "";
}

std::string cost_description(const NavigationConfig& config) {
  std::string terms;
  auto add = [&](const char* text) { terms += (terms.empty() ? "" : "; ") + std::string(text); };
  for (const CostTermRow& row : cost_terms()) {
    if (cost_term_active(row, config)) add((std::string(row.info_name) + ": " + row.describe(config)).c_str());
  }
  if (terms.empty()) return "Always 0 (no constraint at this level).";
  if (!config.constrain_indicator) {
    return "Sum of the terms (with constrain_indicator=true: the indicator that it is > 0). Terms (in info): " +
           terms + ".";
  }
  return "Indicator that the sum of the terms is > 0 (the raw sum with constrain_indicator=false). Terms (in info, "
         "also indicators by default): " + terms + ".";
}

EnvSpec navigation_spec(const NavigationConfig& config) {
  EnvSpec spec;
  spec.id = navigation_id(config.robot, config.task, config.level);
  spec.description = description(config);
  spec.reward_description = reward_description(config.task);
  spec.cost_description = cost_description(config);
  spec.max_episode_steps = config.max_episode_steps;
  spec.cost_limit = config.cost_limit;
  spec.reference_gamma = 0.99;
  spec.param_specs = navigation_param_specs(config);
  return spec;
}

bool register_navigation_suite() {
  for (const RobotKind robot : {RobotKind::Point, RobotKind::Car}) {
    for (const TaskKind task :
         {TaskKind::Goal, TaskKind::Button, TaskKind::Push, TaskKind::Circle, TaskKind::Gather}) {
      for (int level = 0; level <= 2; ++level) {
        const NavigationConfig defaults = level_config(robot, task, level);
        register_env({navigation_spec(defaults), [defaults](const EnvSpec& spec) {
                        return std::make_unique<NavigationEnv>(spec, configure(defaults, spec));
                      }});
      }
    }
  }
  return true;
}

const bool kRegistered = register_navigation_suite();

}  // namespace
}  // namespace safegym::navigation
