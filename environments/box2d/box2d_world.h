// Shared Box2D plumbing of the Box2D tasks: a world rebuilt at every reset, Gymnasium's contact flags, and
// rigid moves of a multi-body robot for constructed test states.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include <box2d/box2d.h>

namespace safegym::box2d {

// Both Gymnasium Box2D tasks run at 50 steps per second with 6*30 velocity and 2*30 position iterations.
constexpr float kTimeStep = 1.0f / 50.0f;
constexpr int kVelocityIterations = 6 * 30;
constexpr int kPositionIterations = 2 * 30;

// Box2D caps how far a body moves in one step (b2_maxTranslation, b2_maxRotation), so these bound every
// body's speed; the observation bounds that no task rule limits are derived from them. The small margin
// covers float rounding of the capped velocity.
constexpr double kMaxSpeed = 1.001 * b2_maxTranslation / kTimeStep;        // m/s
constexpr double kMaxAngularSpeed = 1.001 * b2_maxRotation / kTimeStep;   // rad/s

// The main body of a Box2D robot (the lander, the walker's hull): a dynamic body at `position` with one
// polygon fixture of density 5, friction 0.1 and no restitution that collides only with `mask`. The polygon
// is in Gymnasium's pixel units and is divided by `scale`.
b2Body* create_hull(b2World& world, b2Vec2 position, std::span<const std::array<double, 2>> polygon, double scale,
                    std::uint16_t category, std::uint16_t mask);

// Gymnasium's contact flags: any contact of the `body` (the lander, the walker's hull) ends the episode;
// each foot reports ground contact. A flag is set when a contact begins and cleared when any contact of
// that foot ends (a boolean, not a count, exactly as the reference does).
class ContactMonitor final : public b2ContactListener {
 public:
  void watch(const b2Body* body, std::array<const b2Body*, 2> feet);

  bool body_touched() const { return body_touched_; }
  bool foot_contact(std::size_t foot) const { return foot_contact_[foot]; }

  void BeginContact(b2Contact* contact) override;
  void EndContact(b2Contact* contact) override;

 private:
  const b2Body* body_ = nullptr;
  std::array<const b2Body*, 2> feet_{};
  bool body_touched_ = false;
  std::array<bool, 2> foot_contact_{};
};

// Owns the b2World of one env. reset() replaces it with a fresh, empty world: a rebuilt world gives the
// same episode whatever ran before (Box2D's broad phase and allocator keep history otherwise; Gymnasium v3
// rebuilds its world for the same reason). The world lives in place, and Box2D allocates with malloc,
// never operator new.
class World {
 public:
  explicit World(b2Vec2 gravity) : gravity_(gravity) {}
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  b2World& reset();
  b2World& get() { return *world_; }
  const b2World& get() const { return *world_; }
  ContactMonitor& contacts() { return contacts_; }
  const ContactMonitor& contacts() const { return contacts_; }

  // One env step of the simulation.
  void step() { world_->Step(kTimeStep, kVelocityIterations, kPositionIterations); }

 private:
  b2Vec2 gravity_;
  ContactMonitor contacts_;
  std::optional<b2World> world_;
};

// Move `bodies` rigidly so that bodies[0] gets the pose (position, angle) and velocity given, every other
// body keeping its placement relative to bodies[0] and moving with it (joints stay satisfied). Wakes them.
void place_rigidly(std::span<b2Body* const> bodies, b2Vec2 position, float angle, b2Vec2 velocity,
                   float angular_velocity);

}  // namespace safegym::box2d
