// The navigation robots (Point, Car): their MJCF asset, how they are placed, and which sensors form their part of
// the observation (spec/navigation.md §1, §7.2-7.3).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <safegym/env.h>
#include "environments/mujoco/mujoco_simulation.h"

namespace safegym::navigation {

enum class RobotKind { Point, Car };

// "Point" or "Car", as in the env ids.
const char* robot_name(RobotKind kind);

// The robot's MJCF document (assets/robots/<name>.xml); the world builder adds the scene to it.
std::string_view robot_asset(RobotKind kind);

// The robot inside a compiled world: places it and reads its observation block.
class Robot {
 public:
  Robot(RobotKind kind, const MujocoSimulation& simulation);

  RobotKind kind() const { return kind_; }
  // Size of the robot's observation block: 12 (Point) or 24 (Car).
  std::size_t observation_size() const;
  // The named sensor slices, starting at offset 0, in Safety-Gymnasium's order: accelerometer, velocimeter, gyro,
  // magnetometer, then for Car ballangvel_rear (3) and ballquat_rear as a row-major 3x3 rotation matrix (9).
  std::vector<ObsSlice> observation_layout() const;
  void write_observation(const mjData* data, std::span<double> out) const;

  // Put the robot at rest at (x, y) with heading `heading` (rad, about +z), writing qpos only: Point through its
  // slide and hinge joints, Car through its free joint at height 0.1.
  void place(mjData* data, double x, double y, double heading) const;
  // Heading of the body x axis in the world xy plane (rad).
  double heading(const mjData* data) const;

  int body() const { return body_; }

 private:
  struct SensorBlock {
    std::string name;
    int address;
    int size;        // values written to the observation
    bool as_matrix;  // a quaternion observed as a 3x3 rotation matrix
  };

  RobotKind kind_;
  int body_;
  std::vector<int> qpos_address_;  // Point: x, y, z joints; Car: the free joint
  std::vector<SensorBlock> sensors_;
};

}  // namespace safegym::navigation
