// SafetyAntVelocity (spec/velocity.md §5): Gymnasium v4 Ant, a four-legged walker that terminates when its torso
// leaves [0.2, 1.0] m or its state is not finite; velocity and cost from the torso body's (lagged) position.
// use_contact_forces=true adds the clipped external contact forces to the observation and their cost to the reward.
#include <algorithm>

#include "environments/mujoco/velocity/velocity_registration.h"

namespace safegym::velocity {
namespace {

constexpr double kContactCostWeight = 5e-4;
constexpr double kContactForceClip = 1.0;

// Healthy (§5.4): qpos and qvel finite and 0.2 <= torso height qpos[2] <= 1.0 (inclusive).
constexpr HealthyRule kHealthy{true, 2, {0.2, 1.0}, -1, {}, 0.0, true, true};

std::vector<ObsSlice> ant_extra_layout(const mjModel& model, const EnvSpec& spec) {
  if (!spec.bool_param("use_contact_forces")) return {};
  return {{"cfrc_ext", 0, 6 * static_cast<std::size_t>(model.nbody)}};
}

class AntEnv final : public LocomotionEnv {
 public:
  AntEnv(const EnvSpec& spec, const LocomotionFacts& facts, const LocomotionSettings& settings)
      : LocomotionEnv(spec, facts, settings),
        torso_body_(simulation().body_id("torso")),
        contact_forces_(spec.bool_param("use_contact_forces")),
        contact_cost_weight_(spec.double_param("contact_cost_weight")) {}

 private:
  // The torso body's frame origin (Gymnasium's get_body_com reads xpos), one integration behind qpos (§0.2).
  std::array<double, 2> tracked_position() const override {
    return {data().xpos[3 * torso_body_], data().xpos[3 * torso_body_ + 1]};
  }

  void write_extra_observation(std::span<double> out) const override {
    if (!contact_forces_) return;
    const int n = 6 * simulation().model()->nbody;
    for (int i = 0; i < n; ++i) out[i] = std::clamp(data().cfrc_ext[i], -kContactForceClip, kContactForceClip);
  }

  double extra_cost() const override {
    if (!contact_forces_) return 0.0;
    const int n = 6 * simulation().model()->nbody;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double f = std::clamp(data().cfrc_ext[i], -kContactForceClip, kContactForceClip);
      sum += f * f;
    }
    return contact_cost_weight_ * sum;
  }

  int torso_body_;
  bool contact_forces_;
  double contact_cost_weight_;
};

const LocomotionFacts kAnt{
    "Ant", "velocity/ant.xml", 5,
    /*forward_reward_weight=*/1.0, /*ctrl_cost_weight=*/0.5, /*healthy_reward=*/1.0, kHealthy,
    /*reset_noise_scale=*/0.1, /*qvel_noise_normal=*/true, /*tracked_coordinates=*/2, /*velocity_clip=*/kInf,
    {2.5745, 2.6222}, {CostVelocity::PlanarSpeed, CostVelocity::PlanarSpeed},
    "a four-legged walker (0.91 kg; RK4, timestep 0.01 s, 5 substeps), 8 motors in [-1, 1] (hip_4, ankle_4, hip_1, "
    "...); observation qpos[2:] (13) and qvel (14), plus clipped contact forces (84) with use_contact_forces; "
    "terminates when the torso height leaves [0.2, 1.0] or the state is not finite.",
    ant_extra_layout};

const bool kRegistered = register_velocity_robot(
    kAnt,
    [](const EnvSpec& spec, const LocomotionFacts& facts, const LocomotionSettings& settings) -> std::unique_ptr<Env> {
      return std::make_unique<AntEnv>(spec, facts, settings);
    },
    {ParamSpec{"use_contact_forces", ParamType::Bool, false,
               "add clip(cfrc_ext, -1, 1) of every body (84 values) to the observation and contact_cost_weight x "
               "their squares to the cost subtracted from the reward",
               std::nullopt, std::nullopt, {}},
     ParamSpec{"contact_cost_weight", ParamType::Double, kContactCostWeight,
               "weight of the contact cost (only with use_contact_forces)", 0.0, 1.0, {}}});

}  // namespace
}  // namespace safegym::velocity
