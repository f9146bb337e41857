// The pseudo-lidar of Safety Gym (spec/navigation.md §7.1): for each object, the bin of its direction in the
// robot's ego frame gets max(0, max_dist - d) / max_dist, d the distance to the object's centre; with aliasing,
// the two neighbouring bins get that reading scaled by how close the direction is to them. Bins take the maximum
// over objects; bin 0 starts at the robot's body +x axis and bins run counter-clockwise.
#pragma once

#include <array>
#include <span>

namespace safegym::navigation {

struct LidarConfig {
  int num_bins = 16;
  double max_dist = 3.0;
  bool alias = true;
};

// Write the lidar of `objects` (world x, y; their z is taken as 0) seen from a robot at `robot_position` (world)
// whose body-to-world rotation is the row-major 3x3 `robot_rotation` into `out` (num_bins values in [0, 1]).
void pseudo_lidar(const std::array<double, 3>& robot_position, std::span<const double, 9> robot_rotation,
                  std::span<const std::array<double, 2>> objects, const LidarConfig& config, std::span<double> out);

}  // namespace safegym::navigation
