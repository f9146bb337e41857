// SafetyWalker2dVelocity (spec/velocity.md §4): Gymnasium v4 Walker2d, a planar biped that terminates when
// unhealthy; the cost constrains its signed forward velocity.
#include "environments/mujoco/velocity/velocity_registration.h"

namespace safegym::velocity {
namespace {

// Healthy (§4.4): height qpos[1] in (0.8, 2.0), pitch qpos[2] in (-1, 1); no finiteness or state-range check.
constexpr HealthyRule kHealthy{true, 1, {0.8, 2.0}, 2, {-1.0, 1.0}, 0.0, false, false};

const LocomotionFacts kWalker2d{
    "Walker2d", "velocity/walker2d.xml", 4,
    /*forward_reward_weight=*/1.0, /*ctrl_cost_weight=*/1e-3, /*healthy_reward=*/1.0, kHealthy,
    /*reset_noise_scale=*/5e-3, /*qvel_noise_normal=*/false, /*tracked_coordinates=*/1, /*velocity_clip=*/10.0,
    {1.7075, 2.3415}, {CostVelocity::SignedX, CostVelocity::SignedX},
    "a planar biped (RK4, timestep 0.002 s, 4 substeps; foot friction 0.9 right, 1.9 left as in v4), 6 motors in "
    "[-1, 1]; observation qpos[1:] (8) and qvel clipped to [-10, 10] (9); terminates when unhealthy (height outside "
    "(0.8, 2) or |pitch| >= 1)."};

const bool kRegistered = register_velocity_robot(kWalker2d, make_plain_locomotion_env);

}  // namespace
}  // namespace safegym::velocity
