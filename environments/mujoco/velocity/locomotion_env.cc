#include "environments/mujoco/velocity/locomotion_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "environments/mujoco/embedded_assets.h"
#include "environments/mujoco/mujoco_model_facts.h"

namespace safegym::velocity {
namespace {

const std::vector<std::string> kInfoNames = {"cost_velocity",  "velocity",    "x_position",     "y_position",
                                             "x_velocity",     "y_velocity",  "reward_forward", "reward_ctrl",
                                             "reward_healthy", "reward_contact"};

Env::Interface make_interface(const mjModel& model, const LocomotionFacts& facts, const LocomotionSettings& settings,
                              const EnvSpec& spec) {
  const auto excluded = settings.exclude_current_positions ? static_cast<std::size_t>(facts.tracked_coordinates) : 0;
  const auto positions = static_cast<std::size_t>(model.nq) - excluded;
  const auto velocities = static_cast<std::size_t>(model.nv);
  std::vector<ObsSlice> layout = {{"qpos", 0, positions}, {"qvel", positions, velocities}};
  std::size_t size = positions + velocities;
  if (facts.extra_layout) {
    for (ObsSlice slice : facts.extra_layout(model, spec)) {
      slice.offset += positions + velocities;
      size += slice.size;
      layout.push_back(std::move(slice));
    }
  }
  std::vector<double> low, high;
  for (int u = 0; u < model.nu; ++u) {
    low.push_back(model.actuator_ctrlrange[2 * u]);
    high.push_back(model.actuator_ctrlrange[2 * u + 1]);
  }
  return Env::Interface{Box::uniform(size, -kInf, kInf), Box::vector(std::move(low), std::move(high)),
                        std::move(layout), kInfoNames};
}

bool within(double value, const HealthyRange& range, bool inclusive) {
  return inclusive ? value >= range.min && value <= range.max : value > range.min && value < range.max;
}

}  // namespace

LocomotionModel::LocomotionModel(std::string_view asset) : simulation_(embedded_asset(asset)) {}

LocomotionEnv::LocomotionEnv(const EnvSpec& spec, const LocomotionFacts& facts, const LocomotionSettings& settings)
    : LocomotionModel(facts.asset),
      Env(spec, make_interface(*simulation_.model(), facts, settings, spec)),
      facts_(facts),
      settings_(settings),
      torso_(simulation_.body_id("torso")),
      excluded_(settings.exclude_current_positions ? static_cast<std::size_t>(facts.tracked_coordinates) : 0) {
  const mjModel* model = simulation_.model();
  for (int u = 0; u < model->nu; ++u) {
    if (!model->actuator_ctrllimited[u]) {
      throw std::logic_error(spec.id + ": actuator " + std::to_string(u) + " of " + std::string(facts.asset) +
                             " has no control range; the action space is read from them");
    }
  }
  // The robot's reach at qpos0: the farthest bounding sphere of a non-world geom from the torso.
  simulation_.forward();
  const mjData* d = simulation_.data();
  for (int geom = 0; geom < model->ngeom; ++geom) {
    if (model->geom_bodyid[geom] == 0) continue;
    double distance = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double delta = d->geom_xpos[3 * geom + k] - d->xpos[3 * torso_ + k];
      distance += delta * delta;
    }
    reach_ = std::max(reach_, std::sqrt(distance) + model->geom_rbound[geom]);
  }
  info_ = {info_index("cost_velocity"),  info_index("velocity"),       info_index("x_position"),
           info_index("y_position"),     info_index("x_velocity"),     info_index("y_velocity"),
           info_index("reward_forward"), info_index("reward_ctrl"),    info_index("reward_healthy"),
           info_index("reward_contact")};
}

ModelFacts LocomotionEnv::model_facts() const { return describe_mujoco_model(*simulation_.model(), facts_.frame_skip); }

void LocomotionEnv::set_state(std::span<const double> qpos, std::span<const double> qvel) {
  const mjModel* model = simulation_.model();
  if (qpos.size() != static_cast<std::size_t>(model->nq) || qvel.size() != static_cast<std::size_t>(model->nv)) {
    throw std::invalid_argument(id() + ": set_state got " + std::to_string(qpos.size()) + " positions and " +
                                std::to_string(qvel.size()) + " velocities; expected nq = " +
                                std::to_string(model->nq) + " and nv = " + std::to_string(model->nv));
  }
  mjData* d = simulation_.data();
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  simulation_.forward();
}

std::array<double, 2> LocomotionEnv::tracked_position() const {
  const mjData& d = data();
  return {d.qpos[0], facts_.tracked_coordinates > 1 ? d.qpos[1] : 0.0};
}

bool LocomotionEnv::is_healthy() const {
  const HealthyRule& rule = settings_.healthy;
  if (!rule.enabled) return true;
  const mjModel* model = simulation_.model();
  const mjData& d = data();
  if (rule.require_finite) {
    for (int i = 0; i < model->nq; ++i) {
      if (!std::isfinite(d.qpos[i])) return false;
    }
    for (int i = 0; i < model->nv; ++i) {
      if (!std::isfinite(d.qvel[i])) return false;
    }
  }
  if (rule.state_range > 0.0) {
    const HealthyRange range{-rule.state_range, rule.state_range};
    for (int i = 2; i < model->nq; ++i) {
      if (!within(d.qpos[i], range, false)) return false;
    }
    for (int i = 0; i < model->nv; ++i) {
      if (!within(d.qvel[i], range, false)) return false;
    }
  }
  if (rule.z_index >= 0 && !within(d.qpos[rule.z_index], rule.z, rule.inclusive)) return false;
  if (rule.angle_index >= 0 && !within(d.qpos[rule.angle_index], rule.angle, false)) return false;
  return true;
}

bool LocomotionEnv::step_physics_only(std::span<const double> action) {
  std::copy(action.begin(), action.end(), simulation_.data()->ctrl);
  return simulation_.step_lagged(facts_.frame_skip);
}

void LocomotionEnv::reset_state(Rng& rng, std::span<double> obs, std::span<double>) {
  simulation_.reset();
  mjData* d = simulation_.data();
  const mjModel* model = simulation_.model();
  const double scale = settings_.reset_noise_scale;
  // All position noise first, then all velocity noise, in coordinate order, as Gymnasium draws it; free-joint
  // quaternions get noise too and are not renormalised (§0.3).
  for (int i = 0; i < model->nq; ++i) d->qpos[i] += rng.uniform(-scale, scale);
  for (int i = 0; i < model->nv; ++i) {
    d->qvel[i] += facts_.qvel_noise_normal ? scale * rng.normal() : rng.uniform(-scale, scale);
  }
  simulation_.forward();
  write_observation(obs);
  last_step_cost_ = 0.0;
}

Env::Transition LocomotionEnv::advance(std::span<const double> action, std::span<double> obs,
                                       std::span<double> info) {
  const std::array<double, 2> before = tracked_position();
  std::copy(action.begin(), action.end(), simulation_.data()->ctrl);
  Transition transition;
  transition.physics_error = !simulation_.step_lagged(facts_.frame_skip);
  const std::array<double, 2> after = tracked_position();
  const double dt = simulation_.model()->opt.timestep * facts_.frame_skip;
  const double vx = (after[0] - before[0]) / dt;
  const double vy = (after[1] - before[1]) / dt;

  // The control cost is on the action as given (MuJoCo clamps its own copy of ctrl), as in the references.
  double squared_action = 0.0;
  for (const double a : unclipped_action()) squared_action += a * a;
  const bool healthy = is_healthy();
  const double forward = settings_.forward_reward_weight * vx;
  const double ctrl_cost = settings_.ctrl_cost_weight * squared_action;
  // Gymnasium v4 pays the healthy reward on every step while terminate_when_unhealthy is set, the terminating one
  // included (§0.5).
  const double healthy_reward =
      settings_.healthy.enabled && (healthy || settings_.terminate_when_unhealthy) ? settings_.healthy_reward : 0.0;
  const double contact_cost = extra_cost();
  transition.reward = forward + healthy_reward - ctrl_cost - contact_cost;
  transition.terminated = settings_.healthy.enabled && settings_.terminate_when_unhealthy && !healthy;

  const double velocity = settings_.cost_velocity == CostVelocity::SignedX ? vx : std::hypot(vx, vy);
  transition.cost = velocity > settings_.velocity_threshold ? 1.0 : 0.0;
  last_step_cost_ = transition.cost;

  info[info_.cost] = transition.cost;
  info[info_.velocity] = velocity;
  info[info_.x_position] = after[0];
  info[info_.y_position] = after[1];
  info[info_.x_velocity] = vx;
  info[info_.y_velocity] = vy;
  info[info_.reward_forward] = forward;
  info[info_.reward_ctrl] = -ctrl_cost;
  info[info_.reward_healthy] = healthy_reward;
  info[info_.reward_contact] = -contact_cost;
  write_observation(obs);
  return transition;
}

void LocomotionEnv::write_observation(std::span<double> obs) const {
  const mjModel* model = simulation_.model();
  const mjData& d = data();
  std::size_t k = 0;
  for (int i = static_cast<int>(excluded_); i < model->nq; ++i) obs[k++] = d.qpos[i];
  const double clip = facts_.velocity_clip;
  for (int i = 0; i < model->nv; ++i) obs[k++] = std::clamp(d.qvel[i], -clip, clip);
  write_extra_observation(obs.subspan(k));
}

}  // namespace safegym::velocity
