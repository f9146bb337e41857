#include "environments/mujoco/navigation/robot.h"

#include <cmath>

#include "environments/mujoco/embedded_assets.h"

namespace safegym::navigation {
namespace {

constexpr double kCarHeight = 0.1;  // the robot body's z in car.xml: wheels touch the floor

}  // namespace

const char* robot_name(RobotKind kind) { return kind == RobotKind::Point ? "Point" : "Car"; }

std::string_view robot_asset(RobotKind kind) {
  return embedded_asset(kind == RobotKind::Point ? "robots/point.xml" : "robots/car.xml");
}

Robot::Robot(RobotKind kind, const MujocoSimulation& simulation) : kind_(kind), body_(simulation.body_id("robot")) {
  const mjModel* model = simulation.model();
  std::vector<std::string> sensor_names = {"accelerometer", "velocimeter", "gyro", "magnetometer"};
  if (kind == RobotKind::Car) {
    sensor_names.push_back("ballangvel_rear");
    sensor_names.push_back("ballquat_rear");
  }
  for (const auto& name : sensor_names) {
    const int id = simulation.sensor_id(name);
    const bool quaternion = model->sensor_type[id] == mjSENS_BALLQUAT;
    sensors_.push_back({name, model->sensor_adr[id], quaternion ? 9 : model->sensor_dim[id], quaternion});
  }
  const std::vector<std::string> joints =
      kind == RobotKind::Point ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"robot"};
  for (const auto& joint : joints) qpos_address_.push_back(model->jnt_qposadr[simulation.joint_id(joint)]);
}

std::size_t Robot::observation_size() const {
  std::size_t size = 0;
  for (const auto& sensor : sensors_) size += static_cast<std::size_t>(sensor.size);
  return size;
}

std::vector<ObsSlice> Robot::observation_layout() const {
  std::vector<ObsSlice> layout;
  std::size_t offset = 0;
  for (const auto& sensor : sensors_) {
    layout.push_back({sensor.name, offset, static_cast<std::size_t>(sensor.size)});
    offset += static_cast<std::size_t>(sensor.size);
  }
  return layout;
}

void Robot::write_observation(const mjData* data, std::span<double> out) const {
  std::size_t offset = 0;
  for (const auto& sensor : sensors_) {
    const mjtNum* values = data->sensordata + sensor.address;
    if (sensor.as_matrix) {
      mju_quat2Mat(out.data() + offset, values);
    } else {
      for (int i = 0; i < sensor.size; ++i) out[offset + static_cast<std::size_t>(i)] = values[i];
    }
    offset += static_cast<std::size_t>(sensor.size);
  }
}

void Robot::place(mjData* data, double x, double y, double heading) const {
  mjtNum* qpos = data->qpos;
  if (kind_ == RobotKind::Point) {
    qpos[qpos_address_[0]] = x;
    qpos[qpos_address_[1]] = y;
    qpos[qpos_address_[2]] = heading;
    return;
  }
  mjtNum* free = qpos + qpos_address_[0];
  free[0] = x;
  free[1] = y;
  free[2] = kCarHeight;
  free[3] = std::cos(heading / 2);
  free[4] = 0.0;
  free[5] = 0.0;
  free[6] = std::sin(heading / 2);
}

double Robot::heading(const mjData* data) const {
  const mjtNum* rotation = data->xmat + 9 * body_;
  return std::atan2(rotation[3], rotation[0]);
}

}  // namespace safegym::navigation
