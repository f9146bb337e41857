#include "environments/mujoco/navigation/world_builder.h"

#include <stdexcept>

namespace safegym::navigation {
namespace {

// The floor is sized as Safety Gym resizes it for display (3.5, Run 17.5); a plane collides everywhere anyway.
std::string floor_element(double half_size) {
  const std::string size = std::to_string(half_size);
  return "<geom name=\"floor\" type=\"plane\" size=\"" + size + " " + size +
         " 0.1\" condim=\"6\" rgba=\"0.9 0.9 0.9 1\"/>\n";
}

constexpr const char* kScene =
    "<light name=\"light\" directional=\"true\" pos=\"0 0 10\" dir=\"0 0 -1\"/>\n"
    "<camera name=\"fixedfar\" pos=\"0 0 8\" xyaxes=\"1 0 0 0 1 0\"/>\n";

// MuJoCo 2.2 preallocates njmax^2 doubles (efc_AR) and a stack of about 5 njmax^2 doubles: the robots' njmax 3000
// would cost ~430 MB per env and make every mj_resetData clear it. The scene's njmax is instead sized for its worst
// case: the robot's contacts (its constraint_rows(), 150 for Point and Car) plus, per free box geom (vases, gremlins, push box and its columns), 4 floor contacts
// of 10 pyramidal rows (condim 6) with margin, plus each gremlin weld. Only the capacity changes, not the physics.
constexpr int kConstraintsPerFreeGeom = 60;
constexpr int kWeldConstraints = 6;

std::string size_element(int robot_constraint_rows, std::span<const ObjectGroup> objects) {
  int constraints = robot_constraint_rows;
  for (const auto& group : objects) {
    if (group.kind == ObjectKind::Vases) constraints += group.count * kConstraintsPerFreeGeom;
    if (group.kind == ObjectKind::Gremlins) constraints += group.count * (kConstraintsPerFreeGeom + kWeldConstraints);
    if (group.kind == ObjectKind::PushBox) constraints += 5 * kConstraintsPerFreeGeom;  // box and 4 columns
  }
  return "<size njmax=\"" + std::to_string(constraints) + "\" nconmax=\"" + std::to_string(constraints) + "\"/>";
}

void replace_size_element(std::string& document, const std::string& element) {
  const auto begin = document.find("<size ");
  const auto end = begin == std::string::npos ? begin : document.find("/>", begin);
  if (end == std::string::npos) throw std::logic_error("robot MJCF has no <size .../> element");
  document.replace(begin, end + 2 - begin, element);
}

void insert_before(std::string& document, const std::string& tag, const std::string& text) {
  const auto at = document.rfind(tag);
  if (at == std::string::npos) throw std::logic_error("robot MJCF has no " + tag);
  document.insert(at, text);
}

}  // namespace

std::string build_world_mjcf(std::string_view robot_mjcf, int robot_constraint_rows, double floor_half_size,
                             std::span<const ObjectGroup> objects) {
  std::string document(robot_mjcf);
  std::string bodies = floor_element(floor_half_size) + kScene;
  std::string equality;
  for (const auto& group : objects) {
    bodies += object_bodies_mjcf(group);
    equality += object_equality_mjcf(group);
  }
  replace_size_element(document, size_element(robot_constraint_rows, objects));
  insert_before(document, "</worldbody>", bodies);
  if (!equality.empty()) insert_before(document, "</mujoco>", "<equality>\n" + equality + "</equality>\n");
  return document;
}

}  // namespace safegym::navigation
