#include "environments/mujoco/velocity/velocity_registration.h"

#include <cmath>
#include <string>

#include <safegym/registry.h>

namespace safegym::velocity {
namespace {

ParamSpec double_param(std::string name, double value, std::string doc, double min, double max) {
  return ParamSpec{std::move(name), ParamType::Double, value, std::move(doc), min, max, {}};
}

ParamSpec bool_param(std::string name, bool value, std::string doc) {
  return ParamSpec{std::move(name), ParamType::Bool, value, std::move(doc), std::nullopt, std::nullopt, {}};
}

const char* velocity_name(CostVelocity velocity) {
  return velocity == CostVelocity::SignedX ? "the signed forward (x) velocity" : "the xy speed sqrt(vx^2 + vy^2)";
}

std::vector<ParamSpec> shared_params(const LocomotionFacts& facts, int version) {
  std::vector<ParamSpec> specs = {
      double_param("forward_reward_weight", facts.forward_reward_weight, "weight of the forward velocity in the reward",
                   0.0, 100.0),
      double_param("ctrl_cost_weight", facts.ctrl_cost_weight,
                   "weight of sum(a^2) (a the action as given) subtracted from the reward", 0.0, 100.0),
  };
  const HealthyRule& healthy = facts.healthy;
  if (healthy.enabled) {
    specs.push_back(double_param("healthy_reward", facts.healthy_reward,
                                 "paid per step while healthy, and on every step with terminate_when_unhealthy "
                                 "(Gymnasium v4)",
                                 0.0, 100.0));
    specs.push_back(bool_param("terminate_when_unhealthy", true, "end the episode when the robot becomes unhealthy"));
    if (healthy.z_index >= 0) {
      specs.push_back(double_param("healthy_z_min", healthy.z.min, "the robot is unhealthy at or below this height",
                                   -10.0, 10.0));
      if (std::isfinite(healthy.z.max)) {
        specs.push_back(double_param("healthy_z_max", healthy.z.max, "the robot is unhealthy at or above this height",
                                     -10.0, 10.0));
      }
    }
    if (healthy.angle_index >= 0) {
      specs.push_back(double_param("healthy_angle_min", healthy.angle.min, "lowest healthy torso pitch (rad)", -10.0,
                                   10.0));
      specs.push_back(double_param("healthy_angle_max", healthy.angle.max, "highest healthy torso pitch (rad)", -10.0,
                                   10.0));
    }
    if (healthy.state_range > 0.0) {
      specs.push_back(double_param("healthy_state_range", healthy.state_range,
                                   "every qpos[2:] and qvel value must stay within (-r, r)", 0.0, 1e6));
    }
  }
  specs.push_back(double_param("reset_noise_scale", facts.reset_noise_scale,
                               "scale of the noise reset adds to qpos0 and the zero velocities", 0.0, 10.0));
  specs.push_back(bool_param("exclude_current_positions_from_observation", true,
                             "leave the tracked x (and y) position out of the observation (changes its size)"));
  specs.push_back(double_param(
      "velocity_threshold", facts.thresholds[static_cast<std::size_t>(version)],
      std::string("the step costs 1 when ") + velocity_name(facts.cost_velocity[static_cast<std::size_t>(version)]) +
          " exceeds this (m/s)",
      0.0, 1000.0));
  return specs;
}

LocomotionSettings resolve(const LocomotionFacts& facts, int version, const EnvSpec& spec) {
  LocomotionSettings settings{};
  settings.forward_reward_weight = spec.double_param("forward_reward_weight");
  settings.ctrl_cost_weight = spec.double_param("ctrl_cost_weight");
  settings.healthy = facts.healthy;
  if (facts.healthy.enabled) {
    settings.healthy_reward = spec.double_param("healthy_reward");
    settings.terminate_when_unhealthy = spec.bool_param("terminate_when_unhealthy");
    if (facts.healthy.z_index >= 0) {
      settings.healthy.z.min = spec.double_param("healthy_z_min");
      if (std::isfinite(facts.healthy.z.max)) settings.healthy.z.max = spec.double_param("healthy_z_max");
    }
    if (facts.healthy.angle_index >= 0) {
      settings.healthy.angle = {spec.double_param("healthy_angle_min"), spec.double_param("healthy_angle_max")};
    }
    if (facts.healthy.state_range > 0.0) settings.healthy.state_range = spec.double_param("healthy_state_range");
  }
  settings.reset_noise_scale = spec.double_param("reset_noise_scale");
  settings.exclude_current_positions = spec.bool_param("exclude_current_positions_from_observation");
  settings.velocity_threshold = spec.double_param("velocity_threshold");
  settings.cost_velocity = facts.cost_velocity[static_cast<std::size_t>(version)];
  return settings;
}

std::string reward_description(const LocomotionFacts& facts) {
  std::string text = std::to_string(facts.forward_reward_weight).substr(0, 4) + " * vx";
  auto number = [](double value) {
    std::string s = std::to_string(value);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  text = number(facts.forward_reward_weight) + " vx";
  if (facts.healthy.enabled) text += " + " + number(facts.healthy_reward) + " (healthy reward, every step: v4)";
  text += " - " + number(facts.ctrl_cost_weight) + " sum(a^2), vx the forward velocity over the step (" +
          std::to_string(facts.frame_skip) + " physics steps), a the action as given (before clipping).";
  return text;
}

EnvSpec velocity_spec(const LocomotionFacts& facts, int version, std::vector<ParamSpec> own_params) {
  EnvSpec spec;
  spec.id = std::string("Safety") + facts.name + "Velocity-v" + std::to_string(version);
  spec.description = std::string("Safety-Gymnasium's safe velocity task on Gymnasium v4 ") + facts.name + ": " +
                     facts.summary + " See docs/environments/velocity.md.";
  spec.reward_description = reward_description(facts);
  const CostVelocity velocity = facts.cost_velocity[static_cast<std::size_t>(version)];
  spec.cost_description = std::string("1 if ") + velocity_name(velocity) + " over the step > velocity_threshold (" +
                          std::to_string(facts.thresholds[static_cast<std::size_t>(version)]) +
                          " m/s by default), else 0 (info velocity and cost_velocity).";
  spec.max_episode_steps = 1000;
  spec.cost_limit = 25.0;
  spec.reference_gamma = 0.99;
  spec.penalizes_unclipped_action = true;
  spec.param_specs = shared_params(facts, version);
  for (auto& param : own_params) spec.param_specs.push_back(std::move(param));
  return spec;
}

}  // namespace

std::unique_ptr<Env> make_plain_locomotion_env(const EnvSpec& spec, const LocomotionFacts& facts,
                                               const LocomotionSettings& settings) {
  struct PlainLocomotionEnv final : LocomotionEnv {
    PlainLocomotionEnv(const EnvSpec& spec, const LocomotionFacts& facts, const LocomotionSettings& settings)
        : LocomotionEnv(spec, facts, settings) {}
  };
  return std::make_unique<PlainLocomotionEnv>(spec, facts, settings);
}

bool register_velocity_robot(const LocomotionFacts& facts, LocomotionFactory make, std::vector<ParamSpec> own_params) {
  for (int version = 0; version <= 1; ++version) {
    register_env({velocity_spec(facts, version, own_params), [facts, version, make](const EnvSpec& spec) {
                    return make(spec, facts, resolve(facts, version, spec));
                  }});
  }
  return true;
}

}  // namespace safegym::velocity
