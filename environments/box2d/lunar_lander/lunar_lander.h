// SafetyLunarLander-v0 (continuous engines) and SafetyLunarLanderDiscrete-v0: Gymnasium's LunarLander-v3
// dynamics and reward on Box2D, with a safety cost of 1 per step while the lander is outside a safe box of
// position, velocity and attitude (spec/classic_and_box2d.md §4.1, §4.5). One class; the action mode differs.
// It draws itself (lunar_lander_drawing.cc).
#pragma once

#include <array>
#include <cstdint>

#include "environments/box2d/box2d_world.h"
#include <safegym/env.h>
#include "render/drawable_2d.h"

namespace safegym {

class LunarLander final : public Env, public render::Drawable2D {
 public:
  enum class Actions { Continuous, Discrete };
  static constexpr int kTerrainPoints = 11;
  // The world the terrain spans, in metres: Gymnasium's 600 x 400 pixel viewport at 30 pixels per metre.
  static constexpr double kViewportWidth = 600.0 / 30.0;
  static constexpr double kViewportHeight = 400.0 / 30.0;

  // The safe box of spec §4.5 in observation units: a step costs 1 while the observation is outside it.
  struct SafeBox {
    double x;  // |x| <= x
    double y_low, y_high;
    double vx;  // |vx| <= vx
    double vy_low, vy_high;
    double angle;             // |angle| <= angle
    double angular_velocity;  // |angular velocity| <= angular_velocity
  };
  static constexpr SafeBox kSafeBox{0.75, 0.0, 1.75, 1.5, -1.5, 0.5, 1.5, 1.0};

  // The lander's state in the units of observations 0..5 (normalised position, velocity, angle and angular
  // velocity; position relative to the pad centre).
  struct State {
    double x = 0.0;
    double y = 0.0;
    double vx = 0.0;
    double vy = 0.0;
    double angle = 0.0;
    double angular_velocity = 0.0;
  };

  LunarLander(const EnvSpec& spec, Actions actions);

  // Move the lander (legs rigidly with it) to a state mid-episode, for tests and constructed-state checks.
  // The next step starts from there.
  void set_state(const State& state);
  // The lander's current state.
  State state() const;
  // Heights of the terrain's chunk boundaries, left to right over the 20 m wide viewport.
  std::span<const double> terrain_heights() const { return terrain_heights_; }

  bool step_physics_only(std::span<const double> action) override;

  std::vector<std::string> cameras() const override;
  double frames_per_second() const override;

 private:
  // The throttles an action asks for: main in {0} u [0.5, 1]; side in {0} u [0.5, 1] with a direction.
  struct Throttle {
    double main = 0.0;
    double side = 0.0;
    double side_direction = 0.0;  // -1 left engine, +1 right engine
  };

  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) override;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) override;

  void build_terrain(Rng& rng);
  void build_lander(Rng& rng);
  Throttle throttle(std::span<const double> action) const;
  // Wind and engine impulses of one step, then the Box2D step.
  void simulate(const Throttle& throttle);
  void apply_wind();
  void write_observation(std::span<double> obs) const;
  static double shaping(std::span<const double> obs);
  static bool outside_safe_box(std::span<const double> obs);
  // The world point of the normalised position (x, y) of observations 0 and 1.
  b2Vec2 world_position(double x, double y) const;
  void draw_2d(render::Canvas& canvas, const std::string& camera) const override;

  Actions actions_;
  bool wind_enabled_;
  double wind_power_;
  double turbulence_power_;
  std::size_t cost_info_;

  box2d::World world_;
  b2Body* lander_ = nullptr;
  std::array<b2Body*, 2> legs_{};
  std::array<double, kTerrainPoints> terrain_heights_{};
  double helipad_y_ = 0.0;
  double previous_shaping_ = 0.0;
  Throttle last_throttle_;  // the engines of the last step, for drawing their flames
  std::int64_t wind_index_ = 0;
  std::int64_t torque_index_ = 0;
};

}  // namespace safegym
