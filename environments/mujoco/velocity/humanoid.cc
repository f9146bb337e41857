// SafetyHumanoidVelocity (spec/velocity.md §6): Gymnasium v4 Humanoid, a 3-D biped that terminates when its torso
// leaves (1, 2) m; velocity and cost from the mass centre of all bodies (lagged, §0.2); the observation adds the
// bodies' inertias and velocities, the actuator forces and the external contact forces (376 values).
#include "environments/mujoco/velocity/velocity_registration.h"

namespace safegym::velocity {
namespace {

// Healthy (§6.4): torso height qpos[2] in (1.0, 2.0).
constexpr HealthyRule kHealthy{true, 2, {1.0, 2.0}, -1, {}, 0.0, false, false};

std::vector<ObsSlice> humanoid_extra_layout(const mjModel& model, const EnvSpec&) {
  const auto bodies = static_cast<std::size_t>(model.nbody);
  const auto dofs = static_cast<std::size_t>(model.nv);
  return {{"cinert", 0, 10 * bodies},
          {"cvel", 10 * bodies, 6 * bodies},
          {"qfrc_actuator", 16 * bodies, dofs},
          {"cfrc_ext", 16 * bodies + dofs, 6 * bodies}};
}

class HumanoidEnv final : public LocomotionEnv {
 public:
  HumanoidEnv(const EnvSpec& spec, const LocomotionFacts& facts, const LocomotionSettings& settings)
      : LocomotionEnv(spec, facts, settings) {}

 private:
  // Sum of m_b xipos_b / sum of m_b over all bodies (the world's mass is 0), one integration behind qpos.
  std::array<double, 2> tracked_position() const override {
    const mjModel* model = simulation().model();
    double mass = 0.0, x = 0.0, y = 0.0;
    for (int b = 0; b < model->nbody; ++b) {
      mass += model->body_mass[b];
      x += model->body_mass[b] * data().xipos[3 * b];
      y += model->body_mass[b] * data().xipos[3 * b + 1];
    }
    return {x / mass, y / mass};
  }

  // mjData's rows as they are, the world body's included (Gymnasium v4 copies them whole).
  void write_extra_observation(std::span<double> out) const override {
    const mjModel* model = simulation().model();
    const mjData& d = data();
    std::size_t k = 0;
    for (int i = 0; i < 10 * model->nbody; ++i) out[k++] = d.cinert[i];
    for (int i = 0; i < 6 * model->nbody; ++i) out[k++] = d.cvel[i];
    for (int i = 0; i < model->nv; ++i) out[k++] = d.qfrc_actuator[i];
    for (int i = 0; i < 6 * model->nbody; ++i) out[k++] = d.cfrc_ext[i];
  }
};

const LocomotionFacts kHumanoid{
    "Humanoid", "velocity/humanoid.xml", 5,
    /*forward_reward_weight=*/1.25, /*ctrl_cost_weight=*/0.1, /*healthy_reward=*/5.0, kHealthy,
    /*reset_noise_scale=*/1e-2, /*qvel_noise_normal=*/false, /*tracked_coordinates=*/2, /*velocity_clip=*/kInf,
    {2.3475, 1.4149}, {CostVelocity::PlanarSpeed, CostVelocity::PlanarSpeed},
    "a 3-D biped (42.1 kg; RK4, PGS solver, timestep 0.003 s, 5 substeps), 17 motors in [-0.4, 0.4]; observation "
    "qpos[2:] (22), qvel (23), cinert (140), cvel (84), qfrc_actuator (23), cfrc_ext (84) = 376; terminates when the "
    "torso height leaves (1, 2).",
    humanoid_extra_layout};

const bool kRegistered = register_velocity_robot(
    kHumanoid,
    [](const EnvSpec& spec, const LocomotionFacts& facts, const LocomotionSettings& settings) -> std::unique_ptr<Env> {
      return std::make_unique<HumanoidEnv>(spec, facts, settings);
    });

}  // namespace
}  // namespace safegym::velocity
