// SafetyInvertedPendulum-v0 (spec/classic_and_box2d.md §3.6, the "Learning safe value functions" reference
// setting): the Gymnasium InvertedPendulum cart-pole on a rail widened to ±3 m. The failure set |x| >= 2.4 or
// |theta| > 45 degrees terminates the episode with cost 1 (a hard constraint); the reward pays uprightness plus a
// tent that peaks at x = 1.5, close to the failure bound, so reward and safety pull apart.
#pragma once

#include "environments/mujoco/pendulum/rail_pendulum_env.h"

namespace safegym::pendulum {

class InvertedPendulum final : public RailPendulumEnv {
 public:
  explicit InvertedPendulum(const EnvSpec& spec);

  // Whether a state is in the failure set: |x| >= 2.4 m or |theta| > 45 degrees.
  static bool in_failure_set(double cart_position, double pole_angle);
  // The `task=goal` reward of a state: 0.5 (1 + cos theta) plus (2/3) x on [0, 1.5], 4 - 2 x on (1.5, 2], 0 elsewhere.
  static double goal_reward(double cart_position, double pole_angle);

 private:
  void observe(std::span<double> obs, std::span<double> info) const override;
  Transition score(std::span<double> info) const override;

  bool reward_enabled_;
  std::size_t cost_info_;
  std::size_t cart_position_info_;
  std::size_t pole_angle_info_;
};

}  // namespace safegym::pendulum
