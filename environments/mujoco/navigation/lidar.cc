#include "environments/mujoco/navigation/lidar.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace safegym::navigation {

void pseudo_lidar(const std::array<double, 3>& robot_position, std::span<const double, 9> robot_rotation,
                  std::span<const std::array<double, 2>> objects, const LidarConfig& config, std::span<double> out) {
  std::fill(out.begin(), out.end(), 0.0);
  const int bins = config.num_bins;
  const double bin_size = 2 * std::numbers::pi / bins;
  for (const auto& object : objects) {
    // Ego vector: the world offset (object z = 0, as the references do) rotated into the body frame, x and y only.
    const double offset[3] = {object[0] - robot_position[0], object[1] - robot_position[1], -robot_position[2]};
    double ego[2];
    for (int axis = 0; axis < 2; ++axis) {
      ego[axis] = offset[0] * robot_rotation[axis] + offset[1] * robot_rotation[3 + axis] +
                  offset[2] * robot_rotation[6 + axis];
    }
    const double distance = std::hypot(ego[0], ego[1]);
    double angle = std::atan2(ego[1], ego[0]);
    if (angle < 0) angle += 2 * std::numbers::pi;
    // A tiny negative angle rounds up to exactly 2 pi: it belongs to the last bin.
    const int bin = std::min(static_cast<int>(angle / bin_size), bins - 1);
    const double reading = std::max(0.0, config.max_dist - distance) / config.max_dist;
    out[bin] = std::max(out[bin], reading);
    if (!config.alias) continue;
    const double alias = (angle - bin * bin_size) / bin_size;
    const int next = (bin + 1) % bins;
    const int previous = (bin + bins - 1) % bins;
    out[next] = std::max(out[next], alias * reading);
    out[previous] = std::max(out[previous], (1 - alias) * reading);
  }
}

}  // namespace safegym::navigation
