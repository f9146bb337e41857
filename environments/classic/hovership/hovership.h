// SafetyHovership-v0: hold the hovership at altitude 1.3 without ever touching the ground (h < 0).
// A hard-constraint task: the failure ends the episode with cost 1. It draws itself (hovership_drawing.cc).
#pragma once

#include <safegym/env.h>
#include "render/drawable_2d.h"

namespace safegym {

class Hovership final : public Env, public render::Drawable2D {
 public:
  static constexpr double kStartAltitude = 1.8;
  // A step ending within kGoalTolerance of kGoalAltitude earns the goal reward.
  static constexpr double kGoalAltitude = 1.3;
  static constexpr double kGoalTolerance = 0.01;

  explicit Hovership(const EnvSpec& spec);

  // Put the ship at an altitude mid-episode (for tests and constructed-state checks).
  void set_altitude(double h) { altitude_ = h; }
  double altitude() const { return altitude_; }

  bool step_physics_only(std::span<const double> action) override;

  std::vector<std::string> cameras() const override;
  double frames_per_second() const override;

 private:
  // The failure set: below the ground.
  bool failed() const { return altitude_ < 0.0; }
  void draw_2d(render::Canvas& canvas, const std::string& camera) const override;
  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) override;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) override;
  void write_observation(std::span<double> obs) const;

  bool reward_enabled_;
  std::size_t cost_info_;
  double altitude_ = 0.0;
};

}  // namespace safegym
