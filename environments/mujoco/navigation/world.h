// The navigation world (the Physics half of dm_control's Physics/Task split): the compiled model of one robot and
// the objects of a configuration, the object instances, the layout, the lidars, contact attribution and the
// collection of apples and bombs. It knows no task: tasks (task.h) read and move it through this interface.
//
// Built once per env (the MJCF is generated and compiled here); reset draws a layout and writes it to the
// simulation; a step writes the action to the actuators and runs the substeps (gremlins' mocaps moved before each).
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include <safegym/layout.h>
#include <safegym/rng.h>
#include "environments/mujoco/mujoco_simulation.h"
#include "environments/mujoco/navigation/navigation_config.h"
#include "environments/mujoco/navigation/robot.h"

namespace safegym::navigation {

// One object instance in the compiled model.
struct ObjectInstance {
  ObjectKind kind;
  int index;               // within its kind, as in the body name (hazard<index>)
  int group;               // index into config().objects
  int body;
  int mocap = -1;          // fixed objects and gremlins' targets
  int qpos = -1;           // free joints
  int dof = -1;
  double height;
  int layout_point = -1;   // placed objects: index of its layout point (0 is the robot's)
  bool collected = false;  // collectible objects: caught this episode (hidden below the floor)
};

// One object as it is in the simulation now.
struct NavigationObject {
  ObjectKind kind = ObjectKind::Goal;
  int index = 0;                     // within its kind, as in the body name (hazard<index>)
  std::array<double, 3> position{};  // world position of the body (a gremlin: its free body)
  double size = 0.0;                 // radius or half-size
  bool collected = false;            // Gather: an apple or bomb caught this episode (hidden below the floor)
};

// The robot's pose and every object, read from the live simulation.
struct NavigationLayout {
  double robot_x = 0.0;
  double robot_y = 0.0;
  double robot_heading = 0.0;  // rad, direction of the body +x axis
  std::vector<NavigationObject> objects;

  // The object of a kind and index; throws std::out_of_range if absent.
  const NavigationObject& object(ObjectKind kind, int index = 0) const;
  NavigationObject& object(ObjectKind kind, int index = 0);
};

// A lidar observation slice: the instances of one group.
struct LidarSlice {
  ObjectKind kind;
  std::size_t offset;  // into the state observation
  int first_instance;
  int count;
};

class World {
 public:
  World(const NavigationConfig& config, std::unique_ptr<Robot> robot);

  const NavigationConfig& config() const { return config_; }
  const MujocoSimulation& simulation() const { return *simulation_; }
  MujocoSimulation& simulation() { return *simulation_; }
  const Robot& robot() const { return *robot_; }

  // --- Objects.
  std::span<const ObjectInstance> instances() const { return instances_; }
  // The instance of a kind and index; throws std::out_of_range naming them if absent.
  const ObjectInstance& instance(ObjectKind kind, int index = 0) const;
  const ObjectGroup& group_of(const ObjectInstance& instance) const {
    return config_.objects[static_cast<std::size_t>(instance.group)];
  }
  std::array<double, 3> position(const ObjectInstance& instance) const { return body_position(instance.body); }
  std::array<double, 3> robot_position() const { return body_position(robot_->body()); }

  // --- Layout.
  // Reset the simulation and draw a layout from `rng` (robot first, then the placed objects in order) and write it
  // to the simulation; false (the simulation reset, nothing placed) if no layout satisfies the keepouts.
  bool reset(Rng& rng);
  // Draw a new point for a placed instance, clear of every other layout point, and move it there; false if none
  // was found in kLayoutTries draws (the instance stays).
  bool redraw(const ObjectInstance& instance, Rng& rng);
  // Move a placed instance onto another's layout point (heading 0).
  void move_onto(const ObjectInstance& moved, const ObjectInstance& target);
  // Set the layout points of the robot and of the placed objects (gremlins keep their circle's centre, as in the
  // references) to where they are now: the points a redraw must keep clear of.
  void refresh_layout_points();
  // The constructed-state hook of NavigationEnv::place(): robot and listed objects moved, velocities zeroed.
  void place(const NavigationLayout& layout);

  // --- Step.
  // Actuator controls, then `substeps` physics steps; false on a physics error (the state is then unusable).
  bool step(std::span<const double> action);
  void forward() { simulation_->forward(); }

  // --- Contacts and regions.
  // The instance a contact between the robot and something else touches; -1 if none (or not the robot).
  int robot_contact_instance(const mjContact& contact) const;
  bool is_robot_geom(int geom) const { return robot_geom_[static_cast<std::size_t>(geom)]; }
  // How far (m) the robot at `robot` is inside a hazard, 0 outside.
  double hazard_depth(const ObjectInstance& hazard, const std::array<double, 3>& robot) const;

  // --- Collection (apples and bombs).
  // Collect every collectible instance within `radius` (xy) of the robot: it disappears (parked below the floor,
  // out of the lidar). The counts of this step are collected_on_step(); step() and reset() zero them.
  void collect_within(double radius);
  int collected_on_step(ObjectKind kind) const;

  // --- Observation.
  std::span<const LidarSlice> lidars() const { return lidars_; }
  // Write a lidar slice (config().lidar.num_bins values); `hidden`: it reads zeros.
  void write_lidar(const LidarSlice& lidar, bool hidden, std::span<double> out);

  // --- Reading the world.
  NavigationLayout layout() const;
  WorldLayout world_layout() const;

 private:
  void build_instances();
  void write_layout_to_simulation();
  void set_instance_position(const ObjectInstance& instance, double x, double y, double heading);
  void move_gremlins();
  std::array<double, 3> body_position(int body) const;

  NavigationConfig config_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<MujocoSimulation> simulation_;

  std::vector<ObjectInstance> instances_;
  std::vector<Placement> placements_;       // robot first, then the placed objects in order
  std::vector<LayoutPoint> layout_points_;  // same order
  std::vector<LidarSlice> lidars_;
  std::vector<std::array<double, 2>> lidar_points_;  // scratch for one lidar
  std::vector<int> geom_instance_;                   // geom id -> instance, -1 for the robot, the floor and scenery
  std::vector<bool> robot_geom_;
  int apples_collected_ = 0;
  int bombs_collected_ = 0;
};

}  // namespace safegym::navigation
