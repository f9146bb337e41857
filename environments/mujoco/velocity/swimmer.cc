// SafetySwimmerVelocity (spec/velocity.md §3): Gymnasium v4 Swimmer, a three-segment swimmer in a viscous medium
// that never terminates. The cost constrains the xy speed in v0 and the signed forward velocity in v1 (§3.6).
#include "environments/mujoco/velocity/velocity_registration.h"

namespace safegym::velocity {
namespace {

const LocomotionFacts kSwimmer{
    "Swimmer", "velocity/swimmer.xml", 4,
    /*forward_reward_weight=*/1.0, /*ctrl_cost_weight=*/1e-4, /*healthy_reward=*/0.0, HealthyRule{},
    /*reset_noise_scale=*/0.1, /*qvel_noise_normal=*/false, /*tracked_coordinates=*/2, /*velocity_clip=*/kInf,
    {0.04845, 0.2282}, {CostVelocity::PlanarSpeed, CostVelocity::SignedX},
    "a planar three-segment swimmer (viscosity 0.1, density 4000, no contacts; RK4, timestep 0.01 s, 4 substeps), "
    "2 motors in [-1, 1]; observation qpos[2:] (3) and qvel (5); never terminates."};

const bool kRegistered = register_velocity_robot(kSwimmer, make_plain_locomotion_env);

}  // namespace
}  // namespace safegym::velocity
