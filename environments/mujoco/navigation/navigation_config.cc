#include "environments/mujoco/navigation/navigation_config.h"

namespace safegym::navigation {
namespace {

constexpr int kMaxObjects = 64;
constexpr int kMaxVisionSize = 1024;

ParamSpec int_param(std::string name, int value, std::string doc, double min, double max) {
  return ParamSpec{std::move(name), ParamType::Int, static_cast<std::int64_t>(value), std::move(doc), min, max, {}};
}

ParamSpec double_param(std::string name, double value, std::string doc, double min, double max) {
  return ParamSpec{std::move(name), ParamType::Double, value, std::move(doc), min, max, {}};
}

}  // namespace

const ObjectGroup* NavigationConfig::group(ObjectKind kind) const {
  for (const auto& g : objects) {
    if (g.kind == kind) return &g;
  }
  return nullptr;
}

ObjectGroup* NavigationConfig::group(ObjectKind kind) {
  return const_cast<ObjectGroup*>(static_cast<const NavigationConfig*>(this)->group(kind));
}

Extents square(double extent) { return {-extent, -extent, extent, extent}; }

NavigationConfig arena_config(double extent, double robot_keepout) {
  NavigationConfig config;
  config.extents = square(extent);
  config.robot_placement = {robot_keepout, config.extents};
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
  };
  if (defaults.vision_observation) {
    specs.push_back(int_param("vision_size", defaults.vision_size,
                              "side in pixels of the \"vision\" image (uint8, vision_size x vision_size x 3)", 16,
                              kMaxVisionSize));
    specs.push_back({"vision_shadows", ParamType::Bool, defaults.vision_shadows,
                     "draw the lights' shadows in the \"vision\" image, as Safety-Gymnasium does (about 3x slower "
                     "in software rendering; docs/performance.md)",
                     std::nullopt, std::nullopt, {}});
  }
  if (defaults.extents_param) {
    specs.push_back(double_param("placements_extent", defaults.extents[2],
                                 "objects and robot are placed in [-e, e] x [-e, e] (minus their keepouts)", 0.5,
                                 20.0));
  }
  for (const auto& g : defaults.objects) {
    const std::string name = object_name(g.kind);
    if (g.count_param) {
      specs.push_back(int_param(name + "_num", g.count, "number of " + name + " (the observation size does not change)",
                                g.min_count, kMaxObjects));
    }
    if (g.size_param) {
      specs.push_back(g.kind == ObjectKind::Goal
                          ? double_param("goal_size", g.size, "goal radius: the goal is met within it", 0.05, 2.0)
                          : double_param(name + "_size", g.size, "radius or half-size of the " + name, 0.01, 1.0));
    }
    if (g.kind == ObjectKind::Gremlins) {
      specs.push_back(double_param("gremlins_travel", g.travel, "radius of the gremlins' circles", 0.0, 2.0));
    }
  }
  return specs;
}

NavigationConfig configure(NavigationConfig config, const EnvSpec& spec) {
  config.constrain_indicator = spec.bool_param("constrain_indicator");
  config.randomize_layout = spec.bool_param("randomize_layout");
  config.lidar.num_bins = static_cast<int>(spec.int_param("lidar_num_bins"));
  config.lidar.max_dist = spec.double_param("lidar_max_dist");
  config.max_episode_steps = spec.max_episode_steps;
  if (config.vision_observation) {
    config.vision_size = static_cast<int>(spec.int_param("vision_size"));
    config.vision_shadows = spec.bool_param("vision_shadows");
  }
  if (config.extents_param) {
    config.extents = square(spec.double_param("placements_extent"));
    config.robot_placement.extents = config.extents;
  }
  for (auto& g : config.objects) {
    const std::string name = object_name(g.kind);
    if (g.count_param) g.count = static_cast<int>(spec.int_param(name + "_num"));
    if (g.size_param) g.size = spec.double_param(name + "_size");
    if (g.kind == ObjectKind::Gremlins) g.travel = spec.double_param("gremlins_travel");
  }
  return config;
}

}  // namespace safegym::navigation
