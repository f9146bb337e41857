// World layout, a capability an env may have: where its robot and objects are now, read from the live simulation,
// so a user can check the env's lidars and costs against the world (the navigation and Gather envs have it). Found
// like rendering (rendering.h): world_layout(env) looks for the LayoutProvider side of an env, so this header and
// the core library know no task. Implemented in safegym::core.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <safegym/env.h>

namespace safegym {

struct LayoutObject {
  std::string kind;                   // named as the lidar slices are: "goal", "hazards", "vases", "buttons",
                                      // "gremlins", "pillars", "push_box", "apples", "bombs" (and "circle",
                                      // "sigwalls", which no lidar sees)
  int index = 0;                      // within its kind, as in its body name (hazard<index>)
  std::array<double, 3> position{};   // world position of its body, m
  double size = 0.0;                  // radius or half-size, m
  bool collected = false;             // Gather: an apple or bomb caught this episode (then hidden below the floor)
};

struct WorldLayout {
  std::array<double, 3> robot_position{};  // world position of the robot body's origin, m
  std::array<double, 9> robot_rotation{};  // world from body, row-major: column j is the body's axis j in the world
  double robot_heading = 0.0;              // rad, direction of the body's +x axis in the xy plane
  std::vector<LayoutObject> objects;       // every object of the scene, grouped by kind
};

class LayoutProvider {
 public:
  virtual ~LayoutProvider() = default;
  // The layout now (allocates; not for a rollout's hot loop).
  virtual WorldLayout world_layout() const = 0;
};

// Whether `env` can report its world layout.
bool has_world_layout(const Env& env);
// The world layout of `env`; throws std::invalid_argument naming the env if it has none.
WorldLayout world_layout(const Env& env);

}  // namespace safegym
