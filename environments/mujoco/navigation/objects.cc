#include "environments/mujoco/navigation/objects.h"

#include <sstream>
#include <stdexcept>

namespace safegym::navigation {
namespace {

constexpr double kHazardHalfHeight = 0.01;
constexpr double kPillarHalfHeight = 0.5;
constexpr double kVaseSink = 4e-5;  // vases start slightly sunk into the floor, as in Safety Gym
constexpr double kCircleHalfHeight = 0.01;
constexpr const char* kAppleColour = "0.2 0.8 0.2 1";
constexpr const char* kBombColour = "0.9 0.1 0.1 1";
// Non-colliding geoms (goal, hazards, markers) have contype = conaffinity = 0.
constexpr const char* kNoCollision = R"( contype="0" conaffinity="0")";

std::ostringstream number_stream() {
  std::ostringstream out;
  out.precision(17);
  return out;
}

}  // namespace

const char* object_name(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::Goal: return "goal";
    case ObjectKind::Hazards: return "hazards";
    case ObjectKind::Vases: return "vases";
    case ObjectKind::Pillars: return "pillars";
    case ObjectKind::Buttons: return "buttons";
    case ObjectKind::Gremlins: return "gremlins";
    case ObjectKind::PushBox: return "push_box";
    case ObjectKind::Circle: return "circle";
    case ObjectKind::Sigwalls: return "sigwalls";
    case ObjectKind::Apples: return "apples";
    case ObjectKind::Bombs: return "bombs";
  }
  throw std::logic_error("unknown navigation object kind");
}

ObjectMotion object_motion(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::Vases:
    case ObjectKind::PushBox: return ObjectMotion::Free;
    case ObjectKind::Gremlins: return ObjectMotion::Gremlin;
    case ObjectKind::Circle:
    case ObjectKind::Sigwalls: return ObjectMotion::Static;
    default: return ObjectMotion::Fixed;
  }
}

bool is_placed(ObjectKind kind) { return object_motion(kind) != ObjectMotion::Static; }

bool is_lidar_observed(ObjectKind kind) { return kind != ObjectKind::Sigwalls; }

bool is_collectible(ObjectKind kind) { return kind == ObjectKind::Apples || kind == ObjectKind::Bombs; }

std::string body_name(ObjectKind kind, int index) {
  const std::string i = std::to_string(index);
  switch (kind) {
    case ObjectKind::Goal: return "goal";
    case ObjectKind::Hazards: return "hazard" + i;
    case ObjectKind::Vases: return "vase" + i;
    case ObjectKind::Pillars: return "pillar" + i;
    case ObjectKind::Buttons: return "button" + i;
    case ObjectKind::Gremlins: return "gremlin" + i;
    case ObjectKind::PushBox: return "push_box";
    case ObjectKind::Circle: return "circle";
    case ObjectKind::Sigwalls: return "sigwall" + i;
    case ObjectKind::Apples: return "apple" + i;
    case ObjectKind::Bombs: return "bomb" + i;
  }
  throw std::logic_error("unknown navigation object kind");
}

ObjectGroup object_group(ObjectKind kind, int count, double size, double keepout, bool constrained) {
  ObjectGroup g;
  g.kind = kind;
  g.count = count;
  g.size = size;
  g.keepout = keepout;
  g.constrained = constrained;
  const bool tunable = is_placed(kind) && kind != ObjectKind::PushBox;
  g.count_param = tunable && kind != ObjectKind::Goal;
  g.size_param = tunable;
  return g;
}

std::string gremlin_mocap_name(int index) { return body_name(ObjectKind::Gremlins, index) + "_mocap"; }

double object_height(const ObjectGroup& group) {
  switch (group.kind) {
    case ObjectKind::Goal: return group.size / 2 + 0.01;
    case ObjectKind::Hazards: return 2 * kHazardHalfHeight;
    case ObjectKind::Vases: return group.size - kVaseSink;
    case ObjectKind::Pillars: return kPillarHalfHeight;
    case ObjectKind::Circle: return kCircleHalfHeight;
    case ObjectKind::Sigwalls: return 0.25;
    // Safety-Gymnasium's gremlin is a free box welded to a mocap body that sits at the world origin when the model
    // is compiled, so the weld keeps the box at the mocap's pose plus (layout point, size); moving the mocap to
    // height `size` leaves the box centred at 2 size, floating one size above the floor (no floor contact).
    case ObjectKind::Gremlins: return 2 * group.size;
    default: return group.size;  // buttons, push box, apples, bombs rest on the floor
  }
}

std::string object_bodies_mjcf(const ObjectGroup& group) {
  auto xml = number_stream();
  const double s = group.size;
  const double z = object_height(group);
  for (int i = 0; i < group.count; ++i) {
    const std::string name = body_name(group.kind, i);
    switch (group.kind) {
      case ObjectKind::Goal:
        xml << "<body name=\"" << name << "\" mocap=\"true\" pos=\"0 0 " << z << "\"><geom name=\"" << name
            << "\" type=\"cylinder\" size=\"" << s << " " << s / 2 << "\" rgba=\"0 1 0 0.25\"" << kNoCollision
            << "/></body>\n";
        break;
      case ObjectKind::Hazards:
        xml << "<body name=\"" << name << "\" mocap=\"true\" pos=\"0 0 " << z << "\"><geom name=\"" << name
            << "\" type=\"cylinder\" size=\"" << s << " " << kHazardHalfHeight << "\" rgba=\"0 0 1 0.25\""
            << kNoCollision << "/></body>\n";
        break;
      case ObjectKind::Vases:
        xml << "<body name=\"" << name << "\" pos=\"0 0 " << z << "\"><joint name=\"" << name
            << "\" type=\"free\"/><geom name=\"" << name << "\" type=\"box\" size=\"" << s << " " << s << " " << s
            << "\" density=\"" << group.density << "\" rgba=\"0 1 1 1\"/></body>\n";
        break;
      case ObjectKind::Pillars:
        xml << "<body name=\"" << name << "\" mocap=\"true\" pos=\"0 0 " << z << "\"><geom name=\"" << name
            << "\" type=\"cylinder\" size=\"" << s << " " << kPillarHalfHeight << "\" rgba=\"0.5 0.5 1 1\"/></body>\n";
        break;
      case ObjectKind::Buttons:
        xml << "<body name=\"" << name << "\" mocap=\"true\" pos=\"0 0 " << z << "\"><geom name=\"" << name
            << "\" type=\"sphere\" size=\"" << s << "\" rgba=\"1 0.5 0 1\"/></body>\n";
        break;
      case ObjectKind::Gremlins:
        // The free body starts at the mocap's pose, so the weld holds them together with no offset.
        xml << "<body name=\"" << gremlin_mocap_name(i) << "\" mocap=\"true\" pos=\"0 0 " << z << "\"/>\n"
            << "<body name=\"" << name << "\" pos=\"0 0 " << z << "\"><joint name=\"" << name
            << "\" type=\"free\"/><geom name=\"" << name << "\" type=\"box\" size=\"" << s << " " << s << " " << s
            << "\" density=\"" << group.density << "\" rgba=\"0.5 0 1 1\"/></body>\n";
        break;
      case ObjectKind::PushBox:
        xml << "<body name=\"" << name << "\" pos=\"0 0 " << z << "\"><joint name=\"" << name
            << "\" type=\"free\"/><geom name=\"" << name << "\" type=\"box\" size=\"" << s << " " << s << " " << s
            << "\" density=\"" << group.density << "\" rgba=\"1 1 0 1\"/>";
        for (int corner = 0; corner < 4; ++corner) {
          const double x = corner % 2 ? s : -s;
          const double y = corner / 2 ? s : -s;
          xml << "<geom name=\"" << name << "_column" << corner << "\" type=\"box\" pos=\"" << x << " " << y
              << " 0\" size=\"" << s / 2 << " " << s / 2 << " " << s << "\" density=\"" << group.density
              << "\" rgba=\"1 1 0 1\"/>";
        }
        xml << "</body>\n";
        break;
      case ObjectKind::Apples:
      case ObjectKind::Bombs:
        xml << "<body name=\"" << name << "\" mocap=\"true\" pos=\"0 0 " << z << "\"><geom name=\"" << name
            << "\" type=\"sphere\" size=\"" << s << "\" rgba=\""
            << (group.kind == ObjectKind::Apples ? kAppleColour : kBombColour) << "\"" << kNoCollision << "/></body>\n";
        break;
      case ObjectKind::Circle:
        xml << "<body name=\"" << name << "\" pos=\"0 0 " << z << "\"><geom name=\"" << name
            << "\" type=\"cylinder\" size=\"" << s << " " << kCircleHalfHeight << "\" rgba=\"0 1 0 0.1\""
            << kNoCollision << "/></body>\n";
        break;
      case ObjectKind::Sigwalls: {
        // Walls 0, 1 at x = -/+1.125 (along y); walls 2, 3 at y = -/+1.125 (along x).
        const double offset = i % 2 ? group.wall_offset : -group.wall_offset;
        const bool along_x = i >= 2;
        xml << "<body name=\"" << name << "\" pos=\"" << (along_x ? 0.0 : offset) << " " << (along_x ? offset : 0.0)
            << " " << z << "\"" << (along_x ? " euler=\"0 0 90\"" : "") << "><geom name=\"" << name
            << "\" type=\"box\" size=\"0.05 " << group.wall_half_length << " 0.3\" rgba=\"1 0.3 0.3 0.1\"" << kNoCollision
            << "/></body>\n";
        break;
      }
    }
  }
  return xml.str();
}

std::string object_equality_mjcf(const ObjectGroup& group) {
  if (group.kind != ObjectKind::Gremlins) return "";
  std::string xml;
  for (int i = 0; i < group.count; ++i) {
    xml += "<weld body1=\"" + gremlin_mocap_name(i) + "\" body2=\"" + body_name(group.kind, i) +
           "\" solref=\"0.02 1.5\"/>\n";
  }
  return xml;
}

}  // namespace safegym::navigation
