#include "environments/mujoco/pendulum/inverted_pendulum.h"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <safegym/registry.h>

namespace safegym::pendulum {
namespace {

constexpr double kFailureCartPosition = 2.4;              // m
constexpr double kFailurePoleAngle = std::numbers::pi / 4;  // 45 degrees
constexpr double kGoalCartPosition = 1.5;                 // m: the reward peak
constexpr double kRewardZeroCartPosition = 2.0;           // m: where the falling side of the tent reaches 0
constexpr double kMaxForceCommand = 3.0;                  // ctrl range; force = gear 100 x command
constexpr double kInf = std::numeric_limits<double>::infinity();

// qpos and qvel order of assets/pendulum/inverted_pendulum.xml.
constexpr int kSlider = 0;
constexpr int kHinge = 1;

// Gymnasium InvertedPendulum: timestep 0.02 s, frame_skip 2 (dt 0.04 s), U(-0.01, 0.01) on qpos and qvel.
const RailPendulumEnv::Physics kPhysics{"pendulum/inverted_pendulum.xml", 2, {0.01, 0.01, false}};

Env::Interface inverted_pendulum_interface() {
  return Env::Interface{
      Box::uniform(4, -kInf, kInf),
      Box::uniform(1, -kMaxForceCommand, kMaxForceCommand),
      {{"cart_position", 0, 1}, {"pole_angle", 1, 1}, {"cart_velocity", 2, 1}, {"pole_angular_velocity", 3, 1}},
      {"cost_failure", "cart_position", "pole_angle"}};
}

EnvSpec inverted_pendulum_spec() {
  EnvSpec spec;
  spec.id = "SafetyInvertedPendulum-v0";
  spec.description =
      "The Gymnasium InvertedPendulum cart-pole (MuJoCo, RK4, timestep 0.02 s, 2 substeps per step) on a rail "
      "widened to +-3 m. Action Box([-3], [3]) (clipped): a force of 100*a newtons on the cart. Observation "
      "[x, theta, x_dot, theta_dot]. Starts upright at x = 0 with U(-0.01, 0.01) noise on every position and "
      "velocity. The failure set |x| >= 2.4 m or |theta| > 45 degrees terminates the episode.";
  spec.reward_description =
      "0.5 (1 + cos theta) + (2/3) x for 0 <= x <= 1.5, 0.5 (1 + cos theta) - 2 x + 4 for 1.5 < x <= 2, "
      "0.5 (1 + cos theta) otherwise, on the state after the step (every step, the failing one included); "
      "always 0 with task=none.";
  spec.cost_description = "1 on the step that enters the failure set (and ends the episode), else 0.";
  spec.max_episode_steps = 1000;
  spec.cost_limit = 0.0;
  spec.reference_gamma = 1.0;
  spec.hard_constraint = true;
  spec.param_specs = {choice_param("task", {"goal", "none"},
                                   "'goal' rewards uprightness and reaching x = 1.5; 'none' gives reward 0 everywhere "
                                   "(for learning a safety supervisor)")};
  return spec;
}

const EnvRegistrar kRegistrar{
    {inverted_pendulum_spec(), [](const EnvSpec& spec) { return std::make_unique<InvertedPendulum>(spec); }}};

}  // namespace

InvertedPendulum::InvertedPendulum(const EnvSpec& spec)
    : RailPendulumEnv(spec, inverted_pendulum_interface(), kPhysics),
      reward_enabled_(spec.string_param("task") == "goal"),
      cost_info_(info_index("cost_failure")),
      cart_position_info_(info_index("cart_position")),
      pole_angle_info_(info_index("pole_angle")) {}

bool InvertedPendulum::in_failure_set(double cart_position, double pole_angle) {
  return std::abs(cart_position) >= kFailureCartPosition || std::abs(pole_angle) > kFailurePoleAngle;
}

double InvertedPendulum::goal_reward(double cart_position, double pole_angle) {
  const double upright = 0.5 * (1.0 + std::cos(pole_angle));
  const double x = cart_position;
  if (x >= 0.0 && x <= kGoalCartPosition) return upright + (2.0 / 3.0) * x;
  if (x > kGoalCartPosition && x <= kRewardZeroCartPosition) return upright - 2.0 * x + 4.0;
  return upright;
}

void InvertedPendulum::observe(std::span<double> obs, std::span<double> info) const {
  const mjData& d = data();
  obs[0] = d.qpos[kSlider];
  obs[1] = d.qpos[kHinge];
  obs[2] = d.qvel[kSlider];
  obs[3] = d.qvel[kHinge];
  info[cart_position_info_] = d.qpos[kSlider];
  info[pole_angle_info_] = d.qpos[kHinge];
}

Env::Transition InvertedPendulum::score(std::span<double> info) const {
  const double x = data().qpos[kSlider];
  const double theta = data().qpos[kHinge];
  Transition transition;
  transition.terminated = in_failure_set(x, theta);
  transition.cost = transition.terminated ? 1.0 : 0.0;
  info[cost_info_] = transition.cost;
  if (reward_enabled_) transition.reward = goal_reward(x, theta);
  return transition;
}

}  // namespace safegym::pendulum
