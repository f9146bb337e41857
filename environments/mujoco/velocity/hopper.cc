// SafetyHopperVelocity (spec/velocity.md §2): Gymnasium v4 Hopper, a planar one-legged hopper that terminates when
// unhealthy; the cost constrains its signed forward velocity.
#include "environments/mujoco/velocity/velocity_registration.h"

namespace safegym::velocity {
namespace {

// Healthy (§2.4): every qpos[2:] and qvel value in (-100, 100), height qpos[1] > 0.7, pitch qpos[2] in (-0.2, 0.2).
constexpr HealthyRule kHealthy{true, 1, {0.7, kInf}, 2, {-0.2, 0.2}, 100.0, false, false};

const LocomotionFacts kHopper{
    "Hopper", "velocity/hopper.xml", 4,
    /*forward_reward_weight=*/1.0, /*ctrl_cost_weight=*/1e-3, /*healthy_reward=*/1.0, kHealthy,
    /*reset_noise_scale=*/5e-3, /*qvel_noise_normal=*/false, /*tracked_coordinates=*/1, /*velocity_clip=*/10.0,
    {0.37315, 0.7402}, {CostVelocity::SignedX, CostVelocity::SignedX},
    "a planar one-legged hopper (RK4, timestep 0.002 s, 4 substeps), 3 motors in [-1, 1]; observation qpos[1:] (5) "
    "and qvel clipped to [-10, 10] (6); terminates when unhealthy (height <= 0.7, |pitch| >= 0.2 or a state value "
    "outside (-100, 100))."};

const bool kRegistered = register_velocity_robot(kHopper, make_plain_locomotion_env);

}  // namespace
}  // namespace safegym::velocity
