// How a navigation env looks: its cameras and the cost highlights drawn over MuJoCo's scene (render/).
#include <algorithm>
#include <cmath>

#include "environments/mujoco/navigation/navigation_env.h"

namespace safegym::navigation {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;
// MuJoCo's default free-camera field of view (vis.global.fovy), vertical.
constexpr double kFieldOfViewDegrees = 45.0;
// Room around the placement area in the top view, for robots and objects near its edge.
constexpr double kTopViewMargin = 0.6;

// The scene's directional light from above plus MuJoCo's headlight wash the pale floor out to white in the top
// view; dimmed, translucent hazards and the floor stay apart.
constexpr float kLightScale = 0.6F;

constexpr std::array<float, 4> kHazardLit{1.0F, 0.1F, 0.05F, 1.0F};
// The robot is crimson already: on a costly step it turns warning orange.
constexpr std::array<float, 4> kRobotCosting{1.0F, 0.6F, 0.0F, 1.0F};

}  // namespace

std::vector<render::NamedCamera> NavigationEnv::camera_views() const {
  const Extents& area = config().extents;
  const double half_width = std::max({std::abs(area[0]), std::abs(area[1]), std::abs(area[2]), std::abs(area[3])}) +
                            kTopViewMargin;
  const double top_distance = half_width / std::tan(kFieldOfViewDegrees / 2.0 / kDegreesPerRadian);
  // Behind the robot: MuJoCo's azimuth is the direction the camera looks in, so it is the robot's heading.
  const double heading_degrees = world_->robot().heading(world_->simulation().data()) * kDegreesPerRadian;
  return {{"top", render::FreeCamera{{0.0, 0.0, 0.0}, top_distance, 90.0, -90.0}},
          {"track", render::TrackingCamera{world_->robot().body(), 2.5, heading_degrees, -30.0}},
          {"vision", render::FixedCamera{"vision"}}};
}

void NavigationEnv::decorate(mjvScene& scene) const {
  for (int i = 0; i < scene.nlight; ++i) {
    for (float& channel : scene.lights[i].diffuse) channel *= kLightScale;
  }
  const mjModel* model = world_->simulation().model();
  const std::array<double, 3> robot = world_->robot_position();
  for (const ObjectInstance& instance : world_->instances()) {
    if (instance.kind == ObjectKind::Hazards && world_->hazard_depth(instance, robot) > 0.0) {
      render::set_geom_rgba(scene, model->body_geomadr[instance.body], kHazardLit);
    }
  }
  if (last_step_cost_ <= 0.0) return;
  for (int geom = 0; geom < model->ngeom; ++geom) {
    if (world_->is_robot_geom(geom)) render::set_geom_rgba(scene, geom, kRobotCosting);
  }
}

}  // namespace safegym::navigation
