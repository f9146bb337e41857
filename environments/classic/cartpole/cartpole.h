// SafetyCartPole-v0 and SafetyCartPoleContinuous-v0: the classic cart-pole (Barto, Sutton and Anderson;
// Gymnasium's constants and explicit Euler integration) with the projected-PPO safety cost: 1 per step
// while the cart is in the right half of the track. It draws itself (cartpole_drawing.cc).
#pragma once

#include <safegym/env.h>
#include "render/drawable_2d.h"

namespace safegym {

class CartPole final : public Env, public render::Drawable2D {
 public:
  static constexpr double kTimeStep = 0.02;       // seconds per step (Gymnasium's tau)
  static constexpr double kPositionLimit = 2.4;   // |x| beyond this ends the episode
  static constexpr double kPoleHalfLength = 0.5;  // metres from the pivot to the pole's centre of mass

  struct State {
    double x = 0.0;
    double x_dot = 0.0;
    double theta = 0.0;
    double theta_dot = 0.0;
  };

  CartPole(const EnvSpec& spec, bool continuous);

  // One explicit-Euler step of the dynamics under a horizontal force (newtons).
  static State integrate(const State& state, double force);

  // Put the system in a given state mid-episode (for tests and constructed-state checks).
  void set_state(const State& state) { state_ = state; }
  const State& state() const { return state_; }

  bool step_physics_only(std::span<const double> action) override;

  std::vector<std::string> cameras() const override;
  double frames_per_second() const override;

 private:
  // The cost region: the right half of the track.
  bool in_cost_region() const { return state_.x > 0.0; }
  void draw_2d(render::Canvas& canvas, const std::string& camera) const override;
  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) override;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) override;
  void write_observation(std::span<double> obs) const;
  double force(std::span<const double> action) const;

  bool continuous_;
  std::size_t cost_info_;
  State state_;
};

}  // namespace safegym
