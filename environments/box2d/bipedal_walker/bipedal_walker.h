// SafetyBipedalWalker-v0: Gymnasium's BipedalWalker-v3 (normal terrain) on Box2D, with a safety cost of 1
// per step while the hull pitches beyond a limit (spec/classic_and_box2d.md §4.2, §4.5). It draws itself
// (bipedal_walker_drawing.cc).
#pragma once

#include <array>
#include <cmath>

#include "environments/box2d/box2d_world.h"
#include <safegym/env.h>
#include "render/drawable_2d.h"

namespace safegym {

class BipedalWalker final : public Env, public render::Drawable2D {
 public:
  static constexpr int kTerrainPoints = 200;
  static constexpr double kTerrainSpacing = 14.0 / 30.0;  // metres between terrain points

  explicit BipedalWalker(const EnvSpec& spec);

  // Turn the whole walker rigidly about the hull's centre so the hull has `angle` (radians), at rest, for
  // tests and constructed-state checks. The next step starts from there.
  void set_hull_angle(double angle);
  double hull_angle() const { return hull_->GetAngle(); }
  // Terrain heights at x = i * kTerrainSpacing, i = 0 .. kTerrainPoints - 1.
  std::span<const double> terrain_heights() const { return terrain_heights_; }

  bool step_physics_only(std::span<const double> action) override;

  std::vector<std::string> cameras() const override;
  double frames_per_second() const override;

 private:
  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) override;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) override;

  void build_terrain(Rng& rng);
  void build_walker(Rng& rng);
  // Motor commands of one step, then the Box2D step.
  void simulate(std::span<const double> action);
  void write_observation(std::span<double> obs);
  double shaping() const;
  // The cost condition: the hull pitched beyond the limit.
  bool hull_tilt_costs() const { return std::abs(hull_angle()) > hull_angle_limit_; }
  void draw_2d(render::Canvas& canvas, const std::string& camera) const override;

  double hull_angle_limit_;
  std::size_t cost_info_;

  box2d::World world_;
  b2Body* hull_ = nullptr;
  std::array<b2Body*, 4> legs_{};              // upper 1, lower 1, upper 2, lower 2
  std::array<b2RevoluteJoint*, 4> joints_{};  // hip 1, knee 1, hip 2, knee 2
  std::array<double, kTerrainPoints> terrain_heights_{};
  double previous_shaping_ = 0.0;
};

}  // namespace safegym
