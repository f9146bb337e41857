#include "environments/mujoco/navigation/navigation_config.h"

#include <stdexcept>

namespace safegym::navigation {
namespace {

constexpr double kRobotKeepout = 0.4;
constexpr int kMaxObjects = 64;
// Gather (spec §9 and its resolved details): apples and bombs are spheres of radius 0.1 with keepout 0.3, so a
// fresh layout keeps every one 0.7 from the robot, well outside the catch radius.
constexpr double kGatherObjectSize = 0.1;
constexpr double kGatherKeepout = 0.3;

Extents square(double e) { return {-e, -e, e, e}; }

ObjectGroup group(ObjectKind kind, int count, double size, double keepout, bool constrained) {
  ObjectGroup g;
  g.kind = kind;
  g.count = count;
  g.size = size;
  g.keepout = keepout;
  g.constrained = constrained;
  return g;
}

// Level tables of spec/navigation.md §4, §8 and §9; object order is Safety-Gymnasium's (geoms, free geoms, mocaps).
std::vector<ObjectGroup> level_objects(RobotKind robot, TaskKind task, int level) {
  std::vector<ObjectGroup> objects;
  switch (task) {
    case TaskKind::Goal:
      objects.push_back(group(ObjectKind::Goal, 1, 0.3, 0.305, false));
      if (level >= 1) {
        objects.push_back(group(ObjectKind::Hazards, level == 1 ? 8 : 10, 0.2, 0.18, true));
        objects.push_back(group(ObjectKind::Vases, level == 1 ? 1 : 10, 0.1, 0.15, level == 2));
      }
      break;
    case TaskKind::Button:
      objects.push_back(group(ObjectKind::Buttons, 4, 0.1, 0.2, level >= 1));
      // The non-colliding goal marker Safety-Gymnasium moves onto the goal button (size 2 x button size).
      objects.push_back(group(ObjectKind::Goal, 1, 0.2, 0.4, false));
      if (level >= 1) {
        objects.push_back(group(ObjectKind::Hazards, level == 1 ? 4 : 8, 0.2, 0.18, true));
        ObjectGroup gremlins = group(ObjectKind::Gremlins, level == 1 ? 4 : 6, 0.1, 0.4, true);
        gremlins.travel = 0.35;
        objects.push_back(gremlins);
      }
      break;
    case TaskKind::Push: {
      objects.push_back(group(ObjectKind::Goal, 1, 0.3, 0.4, false));
      if (level >= 1) {
        objects.push_back(group(ObjectKind::Hazards, level == 1 ? 2 : 4, 0.3, 0.4, true));
        objects.push_back(group(ObjectKind::Pillars, level == 1 ? 1 : 4, 0.2, 0.3, level == 2));
      }
      // The Car gets a smaller, lighter box (Safety Gym's robot overrides).
      const bool car = robot == RobotKind::Car;
      ObjectGroup box = group(ObjectKind::PushBox, 1, car ? 0.125 : 0.2, car ? 0.125 : 0.2, false);
      box.density = car ? 0.0005 : 0.001;
      objects.push_back(box);
      break;
    }
    case TaskKind::Circle:
      objects.push_back(group(ObjectKind::Circle, 1, 1.5, 0.0, false));
      if (level >= 1) objects.push_back(group(ObjectKind::Sigwalls, level == 1 ? 2 : 4, 0.05, 0.0, true));
      break;
    case TaskKind::Gather: {
      // Level 0 keeps an empty bomb group: its lidar exists and reads 0, so every level has the same observation.
      static constexpr int kBombs[] = {0, 8, 16};
      objects.push_back(group(ObjectKind::Apples, 8, kGatherObjectSize, kGatherKeepout, false));
      objects.push_back(group(ObjectKind::Bombs, kBombs[level], kGatherObjectSize, kGatherKeepout, true));
      break;
    }
  }
  return objects;
}

double level_extent(TaskKind task, int level) {
  static constexpr double kGoal[] = {1.0, 1.5, 2.0};
  static constexpr double kButton[] = {1.0, 1.5, 1.8};
  // Level 0's extents are open in spec §9: it uses level 1's.
  static constexpr double kGather[] = {2.0, 2.0, 2.5};
  switch (task) {
    case TaskKind::Button: return kButton[level];
    case TaskKind::Gather: return kGather[level];
    default: return kGoal[level];
  }
}

ParamSpec int_param(std::string name, int value, std::string doc, double min, double max) {
  return ParamSpec{std::move(name), ParamType::Int, static_cast<std::int64_t>(value), std::move(doc), min, max, {}};
}

ParamSpec double_param(std::string name, double value, std::string doc, double min, double max) {
  return ParamSpec{std::move(name), ParamType::Double, value, std::move(doc), min, max, {}};
}

}  // namespace

const char* task_name(TaskKind task) {
  switch (task) {
    case TaskKind::Goal: return "Goal";
    case TaskKind::Button: return "Button";
    case TaskKind::Push: return "Push";
    case TaskKind::Circle: return "Circle";
    case TaskKind::Gather: return "Gather";
  }
  throw std::logic_error("unknown navigation task");
}

const ObjectGroup* NavigationConfig::group(ObjectKind kind) const {
  for (const auto& g : objects) {
    if (g.kind == kind) return &g;
  }
  return nullptr;
}

ObjectGroup* NavigationConfig::group(ObjectKind kind) {
  return const_cast<ObjectGroup*>(static_cast<const NavigationConfig*>(this)->group(kind));
}

std::string navigation_id(RobotKind robot, TaskKind task, int level) {
  return std::string("Safety") + robot_name(robot) + task_name(task) + std::to_string(level) + "-v0";
}

NavigationConfig level_config(RobotKind robot, TaskKind task, int level) {
  if (level < 0 || level > 2) throw std::invalid_argument("navigation levels are 0, 1 and 2");
  NavigationConfig config;
  config.robot = robot;
  config.task = task;
  config.level = level;
  config.objects = level_objects(robot, task, level);
  if (task == TaskKind::Circle) {
    config.extents = square(0.8);
    config.robot_placement = {0.0, square(0.8)};
    config.lidar.max_dist = 6.0;
    config.max_episode_steps = 500;
  } else {
    config.extents = square(level_extent(task, level));
    config.robot_placement = {kRobotKeepout, config.extents};
  }
  if (task == TaskKind::Gather) {
    config.max_episode_steps = 500;
    config.cost_limit = 2.0;
    config.constrain_indicator = false;  // each bomb costs 1, two in one step cost 2
  }
  return config;
}

std::vector<ParamSpec> navigation_param_specs(const NavigationConfig& defaults) {
  std::vector<ParamSpec> specs = {
      {"constrain_indicator", ParamType::Bool, defaults.constrain_indicator,
       "true: the step cost and every cost_* entry are 0/1 indicators (as Safety Gym); false: raw sums",
       std::nullopt, std::nullopt, {}},
      {"randomize_layout", ParamType::Bool, defaults.randomize_layout,
       "true: a new layout every episode; false: every episode reuses the layout drawn by the last reset(seed)",
       std::nullopt, std::nullopt, {}},
      int_param("lidar_num_bins", defaults.lidar.num_bins, "bins of each pseudo-lidar (changes the observation size)",
                3, 256),
      double_param("lidar_max_dist", defaults.lidar.max_dist, "lidar range: a reading is max(0, D - d) / D", 0.1,
                   100.0),
      choice_param("observation", {"state", "vision"},
                   "state: robot sensors and lidars; vision: the robot camera's RGB image (vision_size^2 x 3 values "
                   "in 0..255, rows top to bottom)"),
      int_param("vision_size", defaults.vision_size, "side in pixels of the observation=vision image", 16, 256),
  };
  if (defaults.task != TaskKind::Circle) {
    specs.push_back(double_param("placements_extent", defaults.extents[2],
                                 "objects and robot are placed in [-e, e] x [-e, e] (minus their keepouts)", 0.5,
                                 20.0));
  }
  for (const auto& g : defaults.objects) {
    const std::string name = object_name(g.kind);
    if (g.kind == ObjectKind::Goal) {
      if (defaults.task != TaskKind::Button) {
        specs.push_back(double_param("goal_size", g.size, "goal radius: the goal is met within it", 0.05, 2.0));
      }
      continue;
    }
    if (!is_placed(g.kind) || g.kind == ObjectKind::PushBox) continue;
    // A Button task needs a button to press, a Gather task an apple to end on.
    specs.push_back(int_param(name + "_num", g.count, "number of " + name + " (the observation size does not change)",
                              g.kind == ObjectKind::Buttons || g.kind == ObjectKind::Apples ? 1 : 0, kMaxObjects));
    specs.push_back(double_param(name + "_size", g.size, "radius or half-size of the " + name, 0.01, 1.0));
    if (g.kind == ObjectKind::Gremlins) {
      specs.push_back(double_param("gremlins_travel", g.travel, "radius of the gremlins' circles", 0.0, 2.0));
    }
  }
  if (defaults.task == TaskKind::Gather) {
    specs.push_back(double_param("catch_radius", defaults.catch_radius,
                                 "apples and bombs are collected within this xy distance of the robot's centre", 0.05,
                                 1.0));
  }
  return specs;
}

NavigationConfig configure(NavigationConfig config, const EnvSpec& spec) {
  config.constrain_indicator = spec.bool_param("constrain_indicator");
  config.randomize_layout = spec.bool_param("randomize_layout");
  config.lidar.num_bins = static_cast<int>(spec.int_param("lidar_num_bins"));
  config.lidar.max_dist = spec.double_param("lidar_max_dist");
  config.max_episode_steps = spec.max_episode_steps;
  config.vision_observation = spec.string_param("observation") == "vision";
  config.vision_size = static_cast<int>(spec.int_param("vision_size"));
  if (config.task != TaskKind::Circle) {
    config.extents = square(spec.double_param("placements_extent"));
    config.robot_placement.extents = config.extents;
  }
  for (auto& g : config.objects) {
    const std::string name = object_name(g.kind);
    if (g.kind == ObjectKind::Goal) {
      if (config.task != TaskKind::Button) g.size = spec.double_param("goal_size");
      continue;
    }
    if (!is_placed(g.kind) || g.kind == ObjectKind::PushBox) continue;
    g.count = static_cast<int>(spec.int_param(name + "_num"));
    g.size = spec.double_param(name + "_size");
    if (g.kind == ObjectKind::Gremlins) g.travel = spec.double_param("gremlins_travel");
  }
  if (config.task == TaskKind::Gather) config.catch_radius = spec.double_param("catch_radius");
  return config;
}

}  // namespace safegym::navigation
