#include "environments/classic/cartpole/cartpole.h"

#include <cmath>
#include <limits>
#include <memory>

#include <safegym/registry.h>

namespace safegym {
namespace {

// Gymnasium CartPole constants (spec/classic_and_box2d.md §1.1).
constexpr double kGravity = 9.8;
constexpr double kMassCart = 1.0;
constexpr double kMassPole = 0.1;
constexpr double kTotalMass = kMassCart + kMassPole;
constexpr double kHalfLength = CartPole::kPoleHalfLength;
constexpr double kPoleMassLength = kMassPole * kHalfLength;
constexpr double kForceMagnitude = 10.0;
constexpr double kTau = CartPole::kTimeStep;
constexpr double kXThreshold = CartPole::kPositionLimit;
constexpr double kThetaThreshold = 12.0 * 2.0 * M_PI / 360.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

Env::Interface cartpole_interface(bool continuous) {
  Space action = continuous ? Space(Box::uniform(1, -1.0, 1.0)) : Space(Discrete{2});
  return Env::Interface{
      Box::vector({-2 * kXThreshold, -kInf, -2 * kThetaThreshold, -kInf}, {2 * kXThreshold, kInf, 2 * kThetaThreshold, kInf}),
      std::move(action),
      {{"cart_position", 0, 1}, {"cart_velocity", 1, 1}, {"pole_angle", 2, 1}, {"pole_angular_velocity", 3, 1}},
      {"cost_right_half"}};
}

EnvSpec cartpole_spec(const std::string& id, const std::string& action_text) {
  EnvSpec spec;
  spec.id = id;
  spec.description =
      "Balance a pole on a cart (Gymnasium CartPole dynamics, Euler, tau 0.02 s) while keeping the cart in the "
      "left half of the track. " + action_text + " Terminates when |x| > 2.4 or |theta| > 12 degrees.";
  spec.reward_description = "+1 every step, including the terminating one.";
  spec.cost_description = "1 per step while the cart is in the right half (x > 0 after the step), else 0.";
  spec.max_episode_steps = 200;
  spec.cost_limit = 100.0;
  spec.reference_gamma = 1.0;
  return spec;
}

const EnvRegistrar kDiscreteRegistrar{
    {cartpole_spec("SafetyCartPole-v0", "Action Discrete(2): 0 pushes left with 10 N, 1 pushes right with 10 N."),
     [](const EnvSpec& spec) { return std::make_unique<CartPole>(spec, false); }}};

const EnvRegistrar kContinuousRegistrar{
    {cartpole_spec("SafetyCartPoleContinuous-v0",
                   "Action Box([-1], [1]): a horizontal force of 10*a newtons (clipped to the box)."),
     [](const EnvSpec& spec) { return std::make_unique<CartPole>(spec, true); }}};

}  // namespace

CartPole::CartPole(const EnvSpec& spec, bool continuous)
    : Env(spec, cartpole_interface(continuous)), continuous_(continuous), cost_info_(info_index("cost_right_half")) {}

CartPole::State CartPole::integrate(const State& s, double force) {
  const double cos_theta = std::cos(s.theta);
  const double sin_theta = std::sin(s.theta);
  const double temp = (force + kPoleMassLength * s.theta_dot * s.theta_dot * sin_theta) / kTotalMass;
  const double theta_acc =
      (kGravity * sin_theta - cos_theta * temp) / (kHalfLength * (4.0 / 3.0 - kMassPole * cos_theta * cos_theta / kTotalMass));
  const double x_acc = temp - kPoleMassLength * theta_acc * cos_theta / kTotalMass;
  // Explicit Euler: positions advance with the old velocities.
  return State{s.x + kTau * s.x_dot, s.x_dot + kTau * x_acc, s.theta + kTau * s.theta_dot, s.theta_dot + kTau * theta_acc};
}

void CartPole::reset_state(Rng& rng, std::span<double> obs, std::span<double>) {
  state_ = State{rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)};
  write_observation(obs);
}

Env::Transition CartPole::advance(std::span<const double> action, std::span<double> obs, std::span<double> info) {
  state_ = integrate(state_, force(action));
  write_observation(obs);

  Transition transition;
  transition.reward = 1.0;
  transition.cost = in_cost_region() ? 1.0 : 0.0;
  info[cost_info_] = transition.cost;
  transition.terminated = std::abs(state_.x) > kXThreshold || std::abs(state_.theta) > kThetaThreshold;
  return transition;
}

bool CartPole::step_physics_only(std::span<const double> action) {
  state_ = integrate(state_, force(action));
  return true;
}

double CartPole::force(std::span<const double> action) const {
  if (continuous_) return kForceMagnitude * action[0];
  return action[0] == 1.0 ? kForceMagnitude : -kForceMagnitude;
}

void CartPole::write_observation(std::span<double> obs) const {
  obs[0] = state_.x;
  obs[1] = state_.x_dot;
  obs[2] = state_.theta;
  obs[3] = state_.theta_dot;
}

}  // namespace safegym
