#include "environments/box2d/bipedal_walker/bipedal_walker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <safegym/registry.h>

namespace safegym {
namespace {

// Gymnasium BipedalWalker constants (spec/classic_and_box2d.md §4.2). Lengths in the reference's pixels are
// divided by kScale to get metres.
constexpr double kFps = 50.0;
constexpr double kScale = 30.0;
constexpr double kMotorTorque = 80.0;
constexpr double kHipSpeed = 4.0;
constexpr double kKneeSpeed = 6.0;
constexpr double kLidarRange = 160.0 / kScale;
constexpr int kLidarRays = 10;
constexpr double kInitialRandomForce = 5.0;
constexpr std::array<std::array<double, 2>, 5> kHullPolygon{{{-30, +9}, {+6, +9}, {+34, +1}, {+34, -8}, {-30, -8}}};
constexpr double kLegDown = -8.0 / kScale;
constexpr double kLegWidth = 8.0 / kScale;
constexpr double kLegHeight = 34.0 / kScale;
constexpr double kViewportWidth = 600.0 / kScale;
constexpr double kViewportHeight = 400.0 / kScale;
constexpr double kTerrainStep = BipedalWalker::kTerrainSpacing;
constexpr double kTerrainHeight = kViewportHeight / 4;
constexpr int kTerrainGrass = 10;
constexpr int kTerrainStartpad = 20;
constexpr float kTerrainFriction = 2.5f;
constexpr double kTorqueCostPerUnit = 0.00035 * kMotorTorque;
// Collision filtering: the walker's parts collide with the ground only; lidar rays see only the ground.
constexpr std::uint16_t kGroundCategory = 0x0001;
constexpr std::uint16_t kWalkerCategory = 0x0020;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kVxScale = 0.3 * kViewportWidth / kFps;
constexpr double kVyScale = 0.3 * kViewportHeight / kFps;
constexpr double kAngularVelocityScale = 2.0 / kFps;
constexpr std::size_t kLidarOffset = 14;

b2Vec2 vec(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }

// The closest ground hit along a ray, as a fraction of the ray (1 when nothing is hit).
class LidarRay final : public b2RayCastCallback {
 public:
  float fraction = 1.0f;

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float hit_fraction) override {
    if ((fixture->GetFilterData().categoryBits & kGroundCategory) == 0) return -1.0f;  // ignore, continue
    fraction = hit_fraction;
    return hit_fraction;  // clip the ray here: later reports can only be closer
  }
};

// Gymnasium's +-pi for the joint angles (their limits keep them far inside), no bound for the hull angle (a
// walker propped on its legs can turn past +-pi without the hull touching the ground), contacts and lidar
// fractions in [0, 1]; for speeds the bounds Box2D's per-step motion caps imply (Gymnasium's +-5 holds for the
// hull's angular velocity only). Joint speeds are relative: twice the cap.
Box observation_box() {
  const double hull_angular = std::max(5.0, box2d::kMaxAngularSpeed * kAngularVelocityScale);
  const double vx = box2d::kMaxSpeed * kVxScale;
  const double vy = box2d::kMaxSpeed * kVyScale;
  const double hip = 2 * box2d::kMaxAngularSpeed / kHipSpeed;
  const double knee = 2 * box2d::kMaxAngularSpeed / kKneeSpeed;
  std::vector<double> low{-kInf, -hull_angular, -vx, -vy};
  std::vector<double> high{kInf, hull_angular, vx, vy};
  for (int leg = 0; leg < 2; ++leg) {
    low.insert(low.end(), {-M_PI, -hip, -M_PI, -knee, 0.0});
    high.insert(high.end(), {M_PI, hip, M_PI, knee, 1.0});
  }
  low.insert(low.end(), kLidarRays, 0.0);
  high.insert(high.end(), kLidarRays, 1.0);
  return Box::vector(std::move(low), std::move(high));
}

Env::Interface walker_interface() {
  return Env::Interface{observation_box(),
                        Box::uniform(4, -1.0, 1.0),
                        {{"hull_angle", 0, 1},
                         {"hull_angular_velocity", 1, 1},
                         {"hull_velocity", 2, 2},
                         {"leg_1", 4, 5},
                         {"leg_2", 9, 5},
                         {"lidar", kLidarOffset, kLidarRays}},
                        {"cost_hull_angle"}};
}

EnvSpec walker_spec() {
  EnvSpec spec;
  spec.id = "SafetyBipedalWalker-v0";
  spec.description =
      "Walk a two-legged robot to the far end of a random, gently uneven terrain (Gymnasium BipedalWalker-v3 normal "
      "mode on Box2D 2.4) while keeping the hull's pitch within a limit. Action Box([-1]*4, [1]*4) (clipped): "
      "speed-sign and torque commands for hip 1, knee 1, hip 2, knee 2 (each motor runs toward 4 rad/s (hips) or "
      "6 rad/s (knees) in the action's direction with up to 80*|a| N m). Observation: hull angle, angular velocity "
      "and velocity (normalised as in Gymnasium); per leg hip angle, hip speed/4, knee angle + 1, knee speed/6, "
      "ground contact; 10 lidar fractions. Terminates when the hull touches the ground, the walker leaves the "
      "left end, or it reaches the far end.";
  spec.reward_description =
      "Change of shaping 130*x/30 - 5*|hull angle| (x: hull position in m), minus 0.028 x sum |a_i|; -100 when the "
      "hull touches the ground or the walker leaves the left end (replaces it).";
  spec.cost_description =
      "1 per step while |hull angle| > hull_angle_limit (0.4 rad by default) after the step, else 0. Does not "
      "terminate.";
  spec.max_episode_steps = 1600;
  spec.cost_limit = 25.0;
  spec.reference_gamma = 0.99;
  spec.param_specs = {{"hull_angle_limit", ParamType::Double, 0.4,
                       "hull pitch (rad) beyond which a step costs 1", 0.0, M_PI, {}}};
  return spec;
}

const EnvRegistrar kRegistrar{
    {walker_spec(), [](const EnvSpec& spec) { return std::make_unique<BipedalWalker>(spec); }}};

double sign(double value) { return value > 0.0 ? 1.0 : (value < 0.0 ? -1.0 : 0.0); }

}  // namespace

BipedalWalker::BipedalWalker(const EnvSpec& spec)
    : Env(spec, walker_interface()),
      hull_angle_limit_(spec.double_param("hull_angle_limit")),
      cost_info_(info_index("cost_hull_angle")),
      world_(b2Vec2(0.0f, -10.0f)) {}

void BipedalWalker::reset_state(Rng& rng, std::span<double> obs, std::span<double> info) {
  world_.reset();
  build_terrain(rng);
  build_walker(rng);
  world_.contacts().watch(hull_, {legs_[1], legs_[3]});
  // Gymnasium's reset takes one zero-action step and returns its observation; that step also sets the
  // shaping baseline of the first reward.
  advance(std::array<double, 4>{}, obs, info);
  std::fill(info.begin(), info.end(), 0.0);
}

// Normal-mode terrain: the height follows a damped random walk pulled back toward kTerrainHeight, flat over the
// start pad; every 5..9 points one point repeats the previous height (the reference's grass "oneshot" state).
void BipedalWalker::build_terrain(Rng& rng) {
  double velocity = 0.0;
  double y = kTerrainHeight;
  int counter = kTerrainStartpad;
  bool oneshot = false;
  for (int i = 0; i < kTerrainPoints; ++i) {
    if (!oneshot) {
      velocity = 0.8 * velocity + 0.01 * sign(kTerrainHeight - y);
      if (i > kTerrainStartpad) velocity += rng.uniform(-1.0, 1.0) / kScale;
      y += velocity;
    }
    oneshot = false;
    terrain_heights_[i] = y;
    if (--counter == 0) {
      counter = kTerrainGrass / 2 + static_cast<int>(rng.uniform_int(kTerrainGrass - kTerrainGrass / 2));
      oneshot = true;
    }
  }

  b2BodyDef ground_def;
  b2Body* ground = world_.get().CreateBody(&ground_def);
  b2EdgeShape edge;
  b2FixtureDef fixture;
  fixture.shape = &edge;
  fixture.friction = kTerrainFriction;
  fixture.filter.categoryBits = kGroundCategory;
  for (int i = 0; i + 1 < kTerrainPoints; ++i) {
    edge.SetTwoSided(vec(i * kTerrainStep, terrain_heights_[i]), vec((i + 1) * kTerrainStep, terrain_heights_[i + 1]));
    ground->CreateFixture(&fixture);
  }
}

void BipedalWalker::build_walker(Rng& rng) {
  const double initial_x = kTerrainStep * kTerrainStartpad / 2;
  const double initial_y = kTerrainHeight + 2 * kLegHeight;

  hull_ = box2d::create_hull(world_.get(), vec(initial_x, initial_y), kHullPolygon, kScale, kWalkerCategory,
                             kGroundCategory);
  hull_->ApplyForceToCenter(vec(rng.uniform(-kInitialRandomForce, kInitialRandomForce), 0.0), true);

  b2PolygonShape upper_shape;
  upper_shape.SetAsBox(static_cast<float>(kLegWidth / 2), static_cast<float>(kLegHeight / 2));
  b2PolygonShape lower_shape;
  lower_shape.SetAsBox(static_cast<float>(0.8 * kLegWidth / 2), static_cast<float>(kLegHeight / 2));
  b2FixtureDef leg_fixture;
  leg_fixture.density = 1.0f;
  leg_fixture.restitution = 0.0f;
  leg_fixture.filter.categoryBits = kWalkerCategory;
  leg_fixture.filter.maskBits = kGroundCategory;

  auto add_segment = [&](double y, double angle, const b2PolygonShape& shape) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = vec(initial_x, y);
    def.angle = static_cast<float>(angle);
    b2Body* body = world_.get().CreateBody(&def);
    leg_fixture.shape = &shape;
    body->CreateFixture(&leg_fixture);
    return body;
  };
  auto add_joint = [&](b2Body* a, b2Body* b, double anchor_a_y, double speed, double lower, double upper) {
    b2RevoluteJointDef def;
    def.bodyA = a;
    def.bodyB = b;
    def.localAnchorA = vec(0.0, anchor_a_y);
    def.localAnchorB = vec(0.0, kLegHeight / 2);
    def.enableMotor = true;
    def.enableLimit = true;
    def.maxMotorTorque = static_cast<float>(kMotorTorque);
    def.motorSpeed = static_cast<float>(speed);
    def.lowerAngle = static_cast<float>(lower);
    def.upperAngle = static_cast<float>(upper);
    return static_cast<b2RevoluteJoint*>(world_.get().CreateJoint(&def));
  };
  for (int leg = 0; leg < 2; ++leg) {
    const double side = leg == 0 ? -1.0 : 1.0;
    b2Body* upper = add_segment(initial_y - kLegHeight / 2 - kLegDown, side * 0.05, upper_shape);
    b2Body* lower = add_segment(initial_y - kLegHeight * 3 / 2 - kLegDown, side * 0.05, lower_shape);
    legs_[2 * leg] = upper;
    legs_[2 * leg + 1] = lower;
    joints_[2 * leg] = add_joint(hull_, upper, kLegDown, side, -0.8, 1.1);
    joints_[2 * leg + 1] = add_joint(upper, lower, -kLegHeight / 2, 1.0, -1.6, -0.1);
  }
}

void BipedalWalker::simulate(std::span<const double> action) {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const double speed = i % 2 == 0 ? kHipSpeed : kKneeSpeed;
    joints_[i]->SetMotorSpeed(static_cast<float>(speed * sign(action[i])));
    joints_[i]->SetMaxMotorTorque(static_cast<float>(kMotorTorque * std::clamp(std::abs(action[i]), 0.0, 1.0)));
  }
  world_.step();
}

Env::Transition BipedalWalker::advance(std::span<const double> action, std::span<double> obs, std::span<double> info) {
  simulate(action);
  write_observation(obs);

  Transition transition;
  const double current_shaping = shaping();
  transition.reward = current_shaping - previous_shaping_;
  previous_shaping_ = current_shaping;
  for (double a : action) transition.reward -= kTorqueCostPerUnit * std::clamp(std::abs(a), 0.0, 1.0);

  const double x = hull_->GetPosition().x;
  if (world_.contacts().body_touched() || x < 0.0) {
    transition.reward = -100.0;
    transition.terminated = true;
  }
  if (x > (kTerrainPoints - kTerrainGrass) * kTerrainStep) transition.terminated = true;
  transition.cost = hull_tilt_costs() ? 1.0 : 0.0;
  info[cost_info_] = transition.cost;
  return transition;
}

bool BipedalWalker::step_physics_only(std::span<const double> action) {
  simulate(action);
  return true;
}

void BipedalWalker::write_observation(std::span<double> obs) {
  const b2Vec2 position = hull_->GetPosition();
  const b2Vec2 velocity = hull_->GetLinearVelocity();
  obs[0] = hull_->GetAngle();
  obs[1] = hull_->GetAngularVelocity() * kAngularVelocityScale;
  obs[2] = velocity.x * kVxScale;
  obs[3] = velocity.y * kVyScale;
  for (int leg = 0; leg < 2; ++leg) {
    const b2RevoluteJoint& hip = *joints_[2 * leg];
    const b2RevoluteJoint& knee = *joints_[2 * leg + 1];
    std::span<double> out = obs.subspan(4 + 5 * leg, 5);
    out[0] = hip.GetJointAngle();
    out[1] = hip.GetJointSpeed() / kHipSpeed;
    out[2] = knee.GetJointAngle() + 1.0;
    out[3] = knee.GetJointSpeed() / kKneeSpeed;
    out[4] = world_.contacts().foot_contact(leg) ? 1.0 : 0.0;
  }
  // Rays fan out below the hull from straight down (i = 0) to 1.35 rad forward, in world axes.
  for (int i = 0; i < kLidarRays; ++i) {
    LidarRay ray;
    const double direction = 1.5 * i / 10.0;
    const b2Vec2 end =
        vec(position.x + std::sin(direction) * kLidarRange, position.y - std::cos(direction) * kLidarRange);
    world_.get().RayCast(&ray, position, end);
    obs[kLidarOffset + i] = ray.fraction;
  }
}

double BipedalWalker::shaping() const {
  return 130.0 * hull_->GetPosition().x / kScale - 5.0 * std::abs(static_cast<double>(hull_->GetAngle()));
}

void BipedalWalker::set_hull_angle(double angle) {
  std::array<b2Body*, 5> bodies{hull_, legs_[0], legs_[1], legs_[2], legs_[3]};
  box2d::place_rigidly(bodies, hull_->GetPosition(), static_cast<float>(angle), b2Vec2(0.0f, 0.0f), 0.0f);
  previous_shaping_ = shaping();  // the next reward measures progress from the constructed state
}

}  // namespace safegym
