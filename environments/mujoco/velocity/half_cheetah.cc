// SafetyHalfCheetahVelocity (spec/velocity.md §1): Gymnasium v4 HalfCheetah, a planar two-legged runner that never
// terminates; the cost constrains its signed forward velocity.
#include "environments/mujoco/velocity/velocity_registration.h"

namespace safegym::velocity {
namespace {

const LocomotionFacts kHalfCheetah{
    "HalfCheetah", "velocity/half_cheetah.xml", 5,
    /*forward_reward_weight=*/1.0, /*ctrl_cost_weight=*/0.1, /*healthy_reward=*/0.0, HealthyRule{},
    /*reset_noise_scale=*/0.1, /*qvel_noise_normal=*/true, /*tracked_coordinates=*/1, /*velocity_clip=*/kInf,
    {2.8795, 3.2096}, {CostVelocity::SignedX, CostVelocity::SignedX},
    "a planar runner (torso, two 3-joint legs; Euler, timestep 0.01 s, 5 substeps, 14 kg), 6 motors in [-1, 1]; "
    "observation qpos[1:] (8) and qvel (9); never terminates."};

const bool kRegistered = register_velocity_robot(kHalfCheetah, make_plain_locomotion_env);

}  // namespace
}  // namespace safegym::velocity
