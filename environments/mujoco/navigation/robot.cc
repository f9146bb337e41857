#include "environments/mujoco/navigation/robot.h"

#include <cmath>
#include <stdexcept>

namespace safegym::navigation {

void Robot::bind(const MujocoSimulation& simulation) {
  const mjModel* model = simulation.model();
  if (model->nu != action_size()) {
    throw std::logic_error(std::string(name()) + " robot: its MJCF has " + std::to_string(model->nu) +
                           " actuators, its action_size() says " + std::to_string(action_size()));
  }
  body_ = simulation.body_id("robot");
  sensors_.clear();
  for (const auto& sensor : sensor_names()) {
    const int id = simulation.sensor_id(sensor);
    const bool quaternion = model->sensor_type[id] == mjSENS_BALLQUAT;
    sensors_.push_back({sensor, model->sensor_adr[id], quaternion ? 9 : model->sensor_dim[id], quaternion});
  }
  bind_joints(simulation);
}

int Robot::qpos_address(const MujocoSimulation& simulation, const std::string& joint) {
  return simulation.model()->jnt_qposadr[simulation.joint_id(joint)];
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

double Robot::heading(const mjData* data) const {
  const mjtNum* rotation = data->xmat + 9 * body_;
  return std::atan2(rotation[3], rotation[0]);
}

}  // namespace safegym::navigation
