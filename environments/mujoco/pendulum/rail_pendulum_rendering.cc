// How the rail pendulums look: a side view that follows the cart, one of the whole rail, and the cart in red on a
// step that cost.
#include <cmath>

#include "environments/mujoco/pendulum/rail_pendulum_env.h"

namespace safegym::pendulum {
namespace {

constexpr double kPi = 3.14159265358979323846;
// MuJoCo's default free-camera field of view (vis.global.fovy), vertical.
constexpr double kFieldOfViewDegrees = 45.0;
constexpr double kSideAzimuth = 90.0;  // looking along +y: the rail runs across the image
constexpr double kSideElevation = -5.0;
constexpr double kTrackDistance = 3.0;
constexpr double kRailMargin = 0.5;  // m of view beyond each end of the slider range
constexpr double kViewHeight = 0.5;  // m: the camera aims at the middle of the upright pole

constexpr std::array<float, 4> kCartCosting{0.95F, 0.1F, 0.1F, 1.0F};

}  // namespace

std::vector<render::NamedCamera> RailPendulumEnv::camera_views() const {
  const mjModel* model = simulation_.model();
  const int cart = model->jnt_bodyid[0];  // the slider's body
  const double rail_half_length = std::max(std::abs(model->jnt_range[0]), std::abs(model->jnt_range[1]));
  const double rail_distance = (rail_half_length + kRailMargin) / std::tan(kFieldOfViewDegrees / 360.0 * kPi);
  return {{"track", render::TrackingCamera{cart, kTrackDistance, kSideAzimuth, kSideElevation}},
          {"rail", render::FreeCamera{{0.0, 0.0, kViewHeight}, rail_distance, kSideAzimuth, kSideElevation}}};
}

void RailPendulumEnv::decorate(mjvScene& scene) const {
  if (last_step_cost_ <= 0.0) return;
  const mjModel* model = simulation_.model();
  const int cart = model->jnt_bodyid[0];
  for (int k = 0; k < model->body_geomnum[cart]; ++k) {
    render::set_geom_rgba(scene, model->body_geomadr[cart] + k, kCartCosting);
  }
}

}  // namespace safegym::pendulum
