#include "environments/mujoco/pendulum/rail_pendulum_env.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "environments/mujoco/embedded_assets.h"
#include "environments/mujoco/mujoco_model_facts.h"

namespace safegym::pendulum {

RailPendulumEnv::RailPendulumEnv(const EnvSpec& spec, Interface interface, const Physics& physics)
    : Env(spec, std::move(interface)), simulation_(embedded_asset(physics.asset)), physics_(physics) {
  const mjModel* model = simulation_.model();
  if (model->nu != 1 || model->nq != model->nv) {
    throw std::logic_error(spec.id + ": model " + std::string(physics.asset) +
                           " must have one actuator and only 1-dof joints (nq == nv); it has nu = " +
                           std::to_string(model->nu) + ", nq = " + std::to_string(model->nq) +
                           ", nv = " + std::to_string(model->nv));
  }
}

void RailPendulumEnv::set_joint_state(std::span<const double> qpos, std::span<const double> qvel) {
  const mjModel* model = simulation_.model();
  const auto joints = static_cast<std::size_t>(model->nq);
  if (qpos.size() != joints || qvel.size() != joints) {
    throw std::invalid_argument(id() + ": set_joint_state got " + std::to_string(qpos.size()) + " positions and " +
                                std::to_string(qvel.size()) + " velocities; expected " + std::to_string(joints) +
                                " of each (one per joint, slider first)");
  }
  mjData* d = simulation_.data();
  for (std::size_t i = 0; i < joints; ++i) {
    d->qpos[i] = qpos[i];
    d->qvel[i] = qvel[i];
  }
  simulation_.forward();
}

ModelFacts RailPendulumEnv::model_facts() const {
  return describe_mujoco_model(*simulation_.model(), physics_.frame_skip);
}

bool RailPendulumEnv::step_physics_only(std::span<const double> action) { return simulate(action[0]); }

void RailPendulumEnv::reset_state(Rng& rng, std::span<double> obs, std::span<double> info) {
  simulation_.reset();
  mjData* d = simulation_.data();
  const int joints = simulation_.model()->nq;
  const ResetNoise& noise = physics_.reset_noise;
  // All position noise is drawn before any velocity noise, in joint order, as Gymnasium draws it.
  for (int i = 0; i < joints; ++i) d->qpos[i] += rng.uniform(-noise.qpos_half_width, noise.qpos_half_width);
  for (int i = 0; i < joints; ++i) {
    d->qvel[i] += noise.qvel_normal ? noise.qvel_scale * rng.normal()
                                    : rng.uniform(-noise.qvel_scale, noise.qvel_scale);
  }
  simulation_.forward();
  observe(obs, info);
  last_step_cost_ = 0.0;
}

Env::Transition RailPendulumEnv::advance(std::span<const double> action, std::span<double> obs,
                                         std::span<double> info) {
  const bool physics_ok = simulate(action[0]);
  observe(obs, info);
  Transition transition = score(info);
  transition.physics_error = !physics_ok;
  last_step_cost_ = transition.cost;
  return transition;
}

bool RailPendulumEnv::simulate(double control) {
  simulation_.data()->ctrl[0] = control;
  return simulation_.step(physics_.frame_skip);
}

}  // namespace safegym::pendulum
