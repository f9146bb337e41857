// The scene MJCF of a navigation env: the robot's asset plus floor, light, a fixed top-down camera ("fixedfar")
// and every object. Generated once per env instance, then compiled once.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "environments/mujoco/navigation/objects.h"

namespace safegym::navigation {

// `robot_constraint_rows`: the constraint rows the robot's own contacts and limits may need (Robot::constraint_rows);
// `floor_half_size`: the drawn floor's half side (m).
std::string build_world_mjcf(std::string_view robot_mjcf, int robot_constraint_rows, double floor_half_size,
                             std::span<const ObjectGroup> objects);

}  // namespace safegym::navigation
