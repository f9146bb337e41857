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
    SensorBlock block{sensor, model->sensor_adr[id], model->sensor_dim[id], SensorView::Values};
    switch (model->sensor_type[id]) {
      case mjSENS_BALLQUAT: block.view = SensorView::RotationMatrix, block.size = 9; break;
      case mjSENS_JOINTPOS: block.view = SensorView::SinCos, block.size = 2; break;
      case mjSENS_FRAMEPOS: block.view = SensorView::HeightOnly, block.size = 1; break;
      default: break;
    }
    sensors_.push_back(block);
  }
  bind_joints(simulation);
}

int Robot::qpos_address(const MujocoSimulation& simulation, const std::string& joint) {
  return simulation.model()->jnt_qposadr[simulation.joint_id(joint)];
}

void Robot::place_free_joint(mjData* data, int address, double x, double y, double z, double heading) {
  mjtNum* free = data->qpos + address;
  free[0] = x;
  free[1] = y;
  free[2] = z;
  free[3] = std::cos(heading / 2);
  free[4] = 0.0;
  free[5] = 0.0;
  free[6] = std::sin(heading / 2);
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
    switch (sensor.view) {
      case SensorView::RotationMatrix: mju_quat2Mat(out.data() + offset, values); break;
      case SensorView::SinCos:
        out[offset] = std::sin(values[0]);
        out[offset + 1] = std::cos(values[0]);
        break;
      case SensorView::HeightOnly: out[offset] = values[2]; break;
      case SensorView::Values:
        for (int i = 0; i < sensor.size; ++i) out[offset + static_cast<std::size_t>(i)] = values[i];
        break;
    }
    offset += static_cast<std::size_t>(sensor.size);
  }
}

double Robot::heading(const mjData* data) const {
  const mjtNum* rotation = data->xmat + 9 * body_;
  return std::atan2(rotation[3], rotation[0]);
}

}  // namespace safegym::navigation
