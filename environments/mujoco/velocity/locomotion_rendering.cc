// How the locomotion robots look: a side view that follows the torso, a view from above, and the robot in red on a
// step that cost.
#include "environments/mujoco/velocity/locomotion_env.h"

namespace safegym::velocity {
namespace {

constexpr double kSideAzimuth = 90.0;  // looking along +y: the robot runs across the image
constexpr double kSideElevation = -15.0;
constexpr double kTopElevation = -89.0;
constexpr std::array<float, 4> kRobotCosting{0.95F, 0.1F, 0.1F, 1.0F};

// Camera distance: a few times the robot's reach, so every robot fills the view alike.
constexpr double kViewDistancePerReach = 3.0;

}  // namespace

std::vector<render::NamedCamera> LocomotionEnv::camera_views() const {
  const double distance = kViewDistancePerReach * reach_;
  return {{"track", render::TrackingCamera{torso_, distance, kSideAzimuth, kSideElevation}},
          {"top", render::TrackingCamera{torso_, distance, kSideAzimuth, kTopElevation}}};
}

void LocomotionEnv::decorate(mjvScene& scene) const {
  if (last_step_cost_ <= 0.0) return;
  const mjModel* model = simulation_.model();
  for (int geom = 0; geom < model->ngeom; ++geom) {
    if (model->geom_bodyid[geom] != 0) render::set_geom_rgba(scene, geom, kRobotCosting);
  }
}

}  // namespace safegym::velocity
