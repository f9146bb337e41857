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
  // Actuators, each with control range [-1, 1]: the action size. bind() checks it against the model.
  virtual int action_size() const = 0;
  // The sensors that form the robot's observation block, in Safety-Gymnasium's order. A ball-joint quaternion
  // sensor is observed as its row-major 3x3 rotation matrix (9 values).
  virtual std::vector<std::string> sensor_names() const = 0;
  // Layout keepout of the robot (m).
  virtual double keepout() const { return 0.4; }

  // --- In a compiled world.
  // Resolve the robot's body, sensors and joints; throws std::logic_error if the model disagrees with the facts.
  void bind(const MujocoSimulation& simulation);
  // Put the robot at rest at (x, y) with heading `heading` (rad, about +z), writing qpos only.
  virtual void place(mjData* data, double x, double y, double heading) const = 0;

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
  // Resolve the joints place() writes.
  virtual void bind_joints(const MujocoSimulation& simulation) = 0;

 private:
  struct SensorBlock {
    std::string name;
    int address;
    int size;        // values written to the observation
    bool as_matrix;  // a quaternion observed as a 3x3 rotation matrix
  };

  int body_ = -1;
  std::vector<SensorBlock> sensors_;
};

}  // namespace safegym::navigation
