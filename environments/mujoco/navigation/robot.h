// A navigation robot (spec/navigation.md §1, §7.2-7.3): the interface every robot implements, one file per robot
// under robots/ with one registration line (catalog.h). A robot states its facts (name, MJCF, actuators, sensors in
// Safety-Gymnasium's order, placement keepout) and how it is put at a pose; the base class binds the facts to a
// compiled world and reads the sensors into the robot's block of the observation.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <safegym/env.h>
#include <safegym/rng.h>
#include "environments/mujoco/mujoco_simulation.h"

namespace safegym::navigation {

class Robot {
 public:
  virtual ~Robot() = default;

  // --- Facts (valid before bind()).
  // As in the env ids: "Point", "Car".
  virtual const char* name() const = 0;
  // The robot's MJCF document (the world builder adds the scene to it); its root body is named "robot".
  virtual std::string_view mjcf() const = 0;
  // Actuators: the action size. bind() checks it against the model; the action box is the actuators' control
  // ranges (through float32, as Safety-Gymnasium builds it).
  virtual int action_size() const = 0;
  // The action for the env's description: "2 values in [-1, 1]" unless a robot's ranges differ.
  virtual std::string action_summary() const { return std::to_string(action_size()) + " values in [-1, 1]"; }
  // The sensors that form the robot's observation block, in Safety-Gymnasium's order. As Safety-Gymnasium observes
  // them (spec/robots.md §0.3): a ball-joint quaternion sensor as its row-major 3x3 rotation matrix (9 values), a
  // hinge position sensor as (sin, cos) of the angle (2), a frame position sensor by its z only (1), any other
  // sensor as its values.
  virtual std::vector<std::string> sensor_names() const = 0;
  // Layout keepout of the robot (m).
  virtual double keepout() const { return 0.4; }
  // Constraint rows the robot's own contacts and limits may need at once (the world sizes njmax from it).
  virtual int constraint_rows() const { return 150; }

  // --- In a compiled world.
  // Resolve the robot's body, sensors and joints; throws std::logic_error if the model disagrees with the facts.
  void bind(const MujocoSimulation& simulation);
  // Put the robot at rest at (x, y) with heading `heading` (rad, about +z), writing qpos only.
  virtual void place(mjData* data, double x, double y, double heading) const = 0;
  // At reset, after the layout and the task's draws: the robot's own start pose (Ant bends its legs), from `rng`.
  // Default: qpos0's joints, drawing nothing.
  virtual void initialize_pose(mjData*, Rng&) const {}
  // Whether the robot is still alive after a step; the episode terminates when not (Ant's torso on the floor).
  virtual bool is_alive(const mjData*) const { return true; }

  int body() const { return body_; }
  // Size of the robot's observation block and its named slices, starting at offset 0.
  std::size_t observation_size() const;
  std::vector<ObsSlice> observation_layout() const;
  void write_observation(const mjData* data, std::span<double> out) const;
  // Heading of the body x axis in the world xy plane (rad).
  double heading(const mjData* data) const;

 protected:
  // The qpos address of a joint of the robot, for place().
  static int qpos_address(const MujocoSimulation& simulation, const std::string& joint);
  // Write a free joint's pose at qpos[address]: position (x, y, z) and a yaw of `heading` about +z.
  static void place_free_joint(mjData* data, int address, double x, double y, double z, double heading);
  // Resolve the joints place() writes.
  virtual void bind_joints(const MujocoSimulation& simulation) = 0;

 private:
  // How a sensor's values enter the observation.
  enum class SensorView { Values, RotationMatrix, SinCos, HeightOnly };
  struct SensorBlock {
    std::string name;
    int address;
    int size;  // values written to the observation
    SensorView view;
  };

  int body_ = -1;
  std::vector<SensorBlock> sensors_;
};

}  // namespace safegym::navigation
