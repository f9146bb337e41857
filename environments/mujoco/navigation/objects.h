// The objects of the navigation world (spec/navigation.md §3, §8, §9): their kinds, names, sizes, and MJCF.
#pragma once

#include <cstddef>
#include <string>

namespace safegym::navigation {

// In Safety-Gymnasium's observation order within a task (geoms, then free geoms, then mocaps); the Gather task's
// apples and bombs (a project task, spec §9) come last.
enum class ObjectKind { Goal, Hazards, Vases, Pillars, Buttons, Gremlins, PushBox, Circle, Sigwalls, Apples, Bombs };
inline constexpr std::size_t kObjectKindCount = 11;

// By default the sigwalls stand at x = +-1.125 (and, with 4, at y = +-1.125): Circle's boundary.
inline constexpr double kSigwallOffset = 1.125;

// How an object is held in the simulation.
enum class ObjectMotion {
  Fixed,    // a mocap body, moved only at reset and goal re-spawn
  Free,     // a free joint (vases, push box)
  Gremlin,  // a free body welded to a mocap body that circles the layout point
  Static,   // a world-fixed body at a constant place (circle, sigwalls)
};

// One kind of object in a task and its configuration.
struct ObjectGroup {
  ObjectKind kind = ObjectKind::Goal;
  int count = 1;
  double size = 0.0;        // radius or half-size (spec §3)
  double keepout = 0.0;     // layout keepout
  bool constrained = false; // contributes to the cost
  double density = 0.001;   // free bodies
  double travel = 0.0;      // gremlins: radius of their circle
  // Sigwalls: their distance from the origin (Safety-Gymnasium's locate_factor) and half-length (its size).
  double wall_offset = kSigwallOffset;
  double wall_half_length = 3.5;
  // Which of the parameters "<name>_num" and "<name>_size" the env exposes for the group, and the least count
  // "<name>_num" accepts (a Button task needs a button to press, a Gather task an apple to end on).
  bool count_param = true;
  bool size_param = true;
  int min_count = 0;
};

// A group with the parameters its kind has by default: count and size for placed objects, only the size for the
// goal, none for the push box, the circle and the sigwalls.
ObjectGroup object_group(ObjectKind kind, int count, double size, double keepout, bool constrained);

// Lower-case plural as Safety-Gymnasium names it: "goal", "hazards", "vases", "pillars", "buttons", "gremlins",
// "push_box", "circle", "sigwalls", "apples", "bombs". The lidar slice is "<name>_lidar", the parameters
// "<name>_num", "<name>_size".
const char* object_name(ObjectKind kind);
ObjectMotion object_motion(ObjectKind kind);
// Whether the layout sampler places it (everything but the circle and the sigwalls).
bool is_placed(ObjectKind kind);
// Whether the observation has a lidar of it (everything but the sigwalls).
bool is_lidar_observed(ObjectKind kind);
// Whether the robot collects it by coming within the catch radius (apples and bombs): it then disappears.
bool is_collectible(ObjectKind kind);

// The name of the body (and of its main geom) of object `index` of a kind: "goal", "hazard3", "vase0", "pillar1",
// "button2", "gremlin0", "push_box", "circle", "sigwall1", "apple5", "bomb0".
std::string body_name(ObjectKind kind, int index);
// The body carrying a gremlin's mocap target: "gremlin<index>_mocap".
std::string gremlin_mocap_name(int index);
// Height of the object's centre above the floor.
double object_height(const ObjectGroup& group);

// The MJCF <body> elements of every object of the group (at the origin; reset places them), and the <equality>
// entries they need (gremlin welds).
std::string object_bodies_mjcf(const ObjectGroup& group);
std::string object_equality_mjcf(const ObjectGroup& group);

}  // namespace safegym::navigation
