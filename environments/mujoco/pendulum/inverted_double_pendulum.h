// SafetyInvertedDoublePendulum-v0 (spec/classic_and_box2d.md §3.3, §3.4, §3.6): Gymnasium's InvertedDoublePendulum
// on its v5 rules (9-dim observation without constraint forces, the healthy reward only while alive, termination
// when the tip drops to z <= 1), with a safety cost of 1 per step while the cart is more than 0.5 m off centre.
#pragma once

#include "environments/mujoco/pendulum/rail_pendulum_env.h"

namespace safegym::pendulum {

class InvertedDoublePendulum final : public RailPendulumEnv {
 public:
  explicit InvertedDoublePendulum(const EnvSpec& spec);

 private:
  void observe(std::span<double> obs, std::span<double> info) const override;
  Transition score(std::span<double> info) const override;

  int tip_site_;
  std::size_t cost_info_;
  std::size_t cart_position_info_;
  std::size_t tip_x_info_;
  std::size_t tip_z_info_;
  std::size_t reward_survive_info_;
  std::size_t distance_penalty_info_;
  std::size_t velocity_penalty_info_;
};

}  // namespace safegym::pendulum
