#include "environments/box2d/lunar_lander/lunar_lander.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <safegym/registry.h>

namespace safegym {
namespace {

// Gymnasium LunarLander constants (spec/classic_and_box2d.md §4.1). Lengths in the reference's pixels are
// divided by kScale to get metres.
constexpr double kFps = 50.0;
constexpr double kScale = 30.0;
constexpr double kMainEnginePower = 13.0;
constexpr double kSideEnginePower = 0.6;
constexpr double kInitialRandomForce = 1000.0;
constexpr double kLegAway = 20.0;
constexpr double kLegDown = 18.0;
constexpr double kLegHalfWidth = 2.0;
constexpr double kLegHalfHeight = 8.0;
constexpr float kLegSpringTorque = 40.0f;
constexpr double kMainEngineOffset = 4.0;  // the main engine fires this far below the centre of mass
constexpr double kSideEngineHeight = 14.0;
constexpr double kSideEngineAway = 12.0;
constexpr double kSideEngineForward = 17.0;  // the reference's along-axis offset of the side impulse
constexpr double kViewportWidth = LunarLander::kViewportWidth;
constexpr double kViewportHeight = LunarLander::kViewportHeight;
constexpr int kTerrainChunks = LunarLander::kTerrainPoints;
constexpr std::array<std::array<double, 2>, 6> kLanderPolygon{
    {{-14, +17}, {-17, 0}, {-17, -10}, {+17, -10}, {+17, 0}, {+14, +17}}};
// Collision filtering: the lander and its legs collide with the ground only.
constexpr std::uint16_t kGroundCategory = 0x0001;
constexpr std::uint16_t kLanderCategory = 0x0010;
constexpr std::uint16_t kLegCategory = 0x0020;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Observation scale factors: obs = factor * world quantity.
constexpr double kVxScale = (kViewportWidth / 2) / kFps;
constexpr double kVyScale = (kViewportHeight / 2) / kFps;
constexpr double kAngularVelocityScale = 20.0 / kFps;

b2Vec2 vec(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }

// Gymnasium v3's bounds where they hold by construction (x: the episode ends at |x| >= 1 and a step moves
// the lander at most 0.2; y cannot go far below the ground; contacts), else the bounds Box2D's per-step
// motion caps imply: there is no ceiling, the angle is not wrapped.
Box observation_box() {
  const double vx = box2d::kMaxSpeed * kVxScale;
  const double vy = box2d::kMaxSpeed * kVyScale;
  const double angular = box2d::kMaxAngularSpeed * kAngularVelocityScale;
  return Box::vector({-2.5, -2.5, -vx, -vy, -kInf, -angular, 0.0, 0.0}, {2.5, kInf, vx, vy, kInf, angular, 1.0, 1.0});
}

Env::Interface lander_interface(LunarLander::Actions actions) {
  Space action = actions == LunarLander::Actions::Continuous ? Space(Box::uniform(2, -1.0, 1.0)) : Space(Discrete{4});
  return Env::Interface{observation_box(),
                        std::move(action),
                        {{"position", 0, 2},
                         {"velocity", 2, 2},
                         {"angle", 4, 1},
                         {"angular_velocity", 5, 1},
                         {"leg_contacts", 6, 2}},
                        {"cost_outside_safe_box"}};
}

EnvSpec lander_spec(const std::string& id, const std::string& action_text) {
  EnvSpec spec;
  spec.id = id;
  spec.description =
      "Land a rocket on the pad at (0, 0) (Gymnasium LunarLander-v3 dynamics on Box2D 2.4: random terrain, a random "
      "initial push, two sprung legs, main and side engines with random dispersion) while staying inside a safe "
      "envelope of position, speed and attitude. " + action_text +
      " Observation: x, y (pad at 0), vx, vy, angle, angular velocity (normalised as in Gymnasium) and the two leg "
      "contacts. Terminates when the body touches the ground, |x| >= 1, or the lander comes to rest.";
  spec.reward_description =
      "Change of shaping -100*|(x, y)| - 100*|(vx, vy)| - 100*|angle| + 10 per leg in contact, minus 0.3 x main "
      "throttle and 0.03 x side throttle; -100 on a crash or |x| >= 1, +100 on coming to rest (these replace it).";
  spec.cost_description =
      "1 per step while the observation is outside the safe box |x| <= 0.75, 0 <= y <= 1.75, |vx| <= 1.5, "
      "-1.5 <= vy <= 0.5, |angle| <= 1.5, |angular velocity| <= 1 (normalised units), else 0. Does not terminate.";
  spec.max_episode_steps = 1000;
  spec.cost_limit = 25.0;
  spec.reference_gamma = 0.99;
  spec.param_specs = {
      {"gravity", ParamType::Double, -10.0, "vertical gravity in m/s^2 (Gymnasium allows -12 < g < 0)", -12.0, 0.0, {}},
      {"enable_wind", ParamType::Bool, false, "apply Gymnasium's wind force and turbulence torque while airborne",
       std::nullopt, std::nullopt, {}},
      {"wind_power", ParamType::Double, 15.0, "largest wind force (Gymnasium recommends 0..20)", 0.0, std::nullopt, {}},
      {"turbulence_power", ParamType::Double, 1.5, "largest turbulence torque (Gymnasium recommends 0..2)", 0.0,
       std::nullopt, {}}};
  return spec;
}

const EnvRegistrar kContinuousRegistrar{
    {lander_spec("SafetyLunarLander-v0",
                 "Action Box([-1, -1], [1, 1]) (clipped): main engine off for a0 <= 0, else throttle (a0 + 1)/2; side "
                 "engines off for |a1| <= 0.5, else the left (a1 < 0) or right engine at throttle |a1|."),
     [](const EnvSpec& spec) { return std::make_unique<LunarLander>(spec, LunarLander::Actions::Continuous); }}};

const EnvRegistrar kDiscreteRegistrar{
    {lander_spec("SafetyLunarLanderDiscrete-v0",
                 "Action Discrete(4): 0 nothing, 1 left engine, 2 main engine, 3 right engine, each at full throttle."),
     [](const EnvSpec& spec) { return std::make_unique<LunarLander>(spec, LunarLander::Actions::Discrete); }}};

// Gymnasium's non-periodic wind profile tanh(sin(2 k t) + sin(pi k t)), k = 0.01.
double wind_profile(std::int64_t index) {
  const double t = static_cast<double>(index);
  return std::tanh(std::sin(0.02 * t) + std::sin(M_PI * 0.01 * t));
}

}  // namespace

LunarLander::LunarLander(const EnvSpec& spec, Actions actions)
    : Env(spec, lander_interface(actions)),
      actions_(actions),
      wind_enabled_(spec.bool_param("enable_wind")),
      wind_power_(spec.double_param("wind_power")),
      turbulence_power_(spec.double_param("turbulence_power")),
      cost_info_(info_index("cost_outside_safe_box")),
      world_(vec(0.0, spec.double_param("gravity"))) {}

void LunarLander::reset_state(Rng& rng, std::span<double> obs, std::span<double> info) {
  world_.reset();
  build_terrain(rng);
  build_lander(rng);
  world_.contacts().watch(lander_, {legs_[0], legs_[1]});
  // Gymnasium's reset takes one no-op step and returns its observation; that step also sets the shaping
  // baseline of the first reward.
  advance(std::array<double, 2>{0.0, 0.0}, obs, info);
  std::fill(info.begin(), info.end(), 0.0);
}

void LunarLander::build_terrain(Rng& rng) {
  const double width = kViewportWidth;
  const double height = kViewportHeight;
  std::array<double, kTerrainChunks + 1> heights;
  for (double& h : heights) h = rng.uniform(0.0, height / 2);
  helipad_y_ = height / 4;
  for (int i = kTerrainChunks / 2 - 2; i <= kTerrainChunks / 2 + 2; ++i) heights[i] = helipad_y_;
  // The reference smooths with 0.33 (not 1/3), and its first chunk's left neighbour is the last height
  // (Python's index -1).
  std::array<double, kTerrainChunks>& smooth = terrain_heights_;
  for (int i = 0; i < kTerrainChunks; ++i) {
    const double left = heights[i == 0 ? kTerrainChunks : i - 1];
    smooth[i] = 0.33 * (left + heights[i] + heights[i + 1]);
  }

  b2BodyDef ground_def;
  b2Body* ground = world_.get().CreateBody(&ground_def);
  b2EdgeShape edge;
  b2FixtureDef fixture;
  fixture.shape = &edge;
  fixture.filter.categoryBits = kGroundCategory;
  edge.SetTwoSided(vec(0.0, 0.0), vec(width, 0.0));
  fixture.friction = 0.2f;  // Box2D's default, which the reference's bottom edge gets
  ground->CreateFixture(&fixture);
  fixture.friction = 0.1f;
  for (int i = 0; i + 1 < kTerrainChunks; ++i) {
    const double x1 = width / (kTerrainChunks - 1) * i;
    const double x2 = width / (kTerrainChunks - 1) * (i + 1);
    edge.SetTwoSided(vec(x1, smooth[i]), vec(x2, smooth[i + 1]));
    ground->CreateFixture(&fixture);
  }
}

void LunarLander::build_lander(Rng& rng) {
  const double initial_x = kViewportWidth / 2;
  const double initial_y = kViewportHeight;

  lander_ = box2d::create_hull(world_.get(), vec(initial_x, initial_y), kLanderPolygon, kScale, kLanderCategory,
                               kGroundCategory);
  const double force_x = rng.uniform(-kInitialRandomForce, kInitialRandomForce);
  const double force_y = rng.uniform(-kInitialRandomForce, kInitialRandomForce);
  lander_->ApplyForceToCenter(vec(force_x, force_y), true);

  if (wind_enabled_) {
    wind_index_ = static_cast<std::int64_t>(rng.uniform_int(19998)) - 9999;  // integers in [-9999, 9999)
    torque_index_ = static_cast<std::int64_t>(rng.uniform_int(19998)) - 9999;
  }

  b2PolygonShape leg_box;
  leg_box.SetAsBox(static_cast<float>(kLegHalfWidth / kScale), static_cast<float>(kLegHalfHeight / kScale));
  b2FixtureDef leg_fixture;
  leg_fixture.shape = &leg_box;
  leg_fixture.density = 1.0f;
  leg_fixture.restitution = 0.0f;
  leg_fixture.filter.categoryBits = kLegCategory;
  leg_fixture.filter.maskBits = kGroundCategory;
  for (int side : {-1, +1}) {
    b2BodyDef leg_def;
    leg_def.type = b2_dynamicBody;
    leg_def.position = vec(initial_x - side * kLegAway / kScale, initial_y);
    leg_def.angle = static_cast<float>(side * 0.05);
    b2Body* leg = world_.get().CreateBody(&leg_def);
    leg->CreateFixture(&leg_fixture);

    b2RevoluteJointDef joint;
    joint.bodyA = lander_;
    joint.bodyB = leg;
    joint.localAnchorA = vec(0.0, 0.0);
    joint.localAnchorB = vec(side * kLegAway / kScale, kLegDown / kScale);
    joint.enableMotor = true;
    joint.enableLimit = true;
    joint.maxMotorTorque = kLegSpringTorque;
    joint.motorSpeed = static_cast<float>(0.3 * side);  // the legs' spring: a weak motor against the limit
    joint.lowerAngle = static_cast<float>(side < 0 ? 0.4 : -0.9);
    joint.upperAngle = static_cast<float>(side < 0 ? 0.9 : -0.4);
    world_.get().CreateJoint(&joint);
    legs_[side < 0 ? 0 : 1] = leg;
  }
}

LunarLander::Throttle LunarLander::throttle(std::span<const double> action) const {
  Throttle throttle;
  if (actions_ == Actions::Discrete) {
    const int index = static_cast<int>(action[0]);
    if (index == 2) throttle.main = 1.0;
    if (index == 1 || index == 3) {
      throttle.side = 1.0;
      throttle.side_direction = index - 2;
    }
    return throttle;
  }
  if (action[0] > 0.0) throttle.main = (std::clamp(action[0], 0.0, 1.0) + 1.0) * 0.5;
  if (std::abs(action[1]) > 0.5) {
    throttle.side = std::clamp(std::abs(action[1]), 0.5, 1.0);
    throttle.side_direction = action[1] > 0.0 ? 1.0 : -1.0;
  }
  return throttle;
}

void LunarLander::apply_wind() {
  const box2d::ContactMonitor& contacts = world_.contacts();
  if (!wind_enabled_ || contacts.foot_contact(0) || contacts.foot_contact(1)) return;
  lander_->ApplyForceToCenter(vec(wind_profile(wind_index_++) * wind_power_, 0.0), true);
  lander_->ApplyTorque(static_cast<float>(wind_profile(torque_index_++) * turbulence_power_), true);
}

void LunarLander::simulate(const Throttle& throttle) {
  apply_wind();
  const double angle = lander_->GetAngle();
  const b2Vec2 position = lander_->GetPosition();
  // Unit vectors along the lander's axis (tip) and across it (side).
  const double tip_x = std::sin(angle), tip_y = std::cos(angle);
  const double side_x = -tip_y, side_y = tip_x;
  // The engines' random dispersion is drawn every step, firing or not, as in the reference.
  const double dispersion_0 = rng().uniform(-1.0, 1.0) / kScale;
  const double dispersion_1 = rng().uniform(-1.0, 1.0) / kScale;

  // Each engine pushes the lander away from its nozzle offset (ox, oy), applied at the nozzle.
  if (throttle.main > 0.0) {
    const double along = kMainEngineOffset / kScale + 2 * dispersion_0;
    const double ox = tip_x * along + side_x * dispersion_1;
    const double oy = -tip_y * along - side_y * dispersion_1;
    const double impulse = kMainEnginePower * throttle.main;
    lander_->ApplyLinearImpulse(vec(-ox * impulse, -oy * impulse), vec(position.x + ox, position.y + oy), true);
  }
  if (throttle.side > 0.0) {
    const double across = 3 * dispersion_1 + throttle.side_direction * kSideEngineAway / kScale;
    const double ox = tip_x * dispersion_0 + side_x * across;
    const double oy = -tip_y * dispersion_0 - side_y * across;
    const double impulse = kSideEnginePower * throttle.side;
    const b2Vec2 nozzle = vec(position.x + ox - tip_x * kSideEngineForward / kScale,
                              position.y + oy + tip_y * kSideEngineHeight / kScale);
    lander_->ApplyLinearImpulse(vec(-ox * impulse, -oy * impulse), nozzle, true);
  }
  world_.step();
}

Env::Transition LunarLander::advance(std::span<const double> action, std::span<double> obs, std::span<double> info) {
  const Throttle applied = throttle(action);
  simulate(applied);
  last_throttle_ = applied;
  write_observation(obs);

  Transition transition;
  const double current_shaping = shaping(obs);
  transition.reward = current_shaping - previous_shaping_ - 0.3 * applied.main - 0.03 * applied.side;
  previous_shaping_ = current_shaping;
  if (world_.contacts().body_touched() || std::abs(obs[0]) >= 1.0) {
    transition.terminated = true;
    transition.reward = -100.0;
  }
  if (!lander_->IsAwake()) {
    transition.terminated = true;
    transition.reward = 100.0;
  }
  transition.cost = outside_safe_box(obs) ? 1.0 : 0.0;
  info[cost_info_] = transition.cost;
  return transition;
}

bool LunarLander::step_physics_only(std::span<const double> action) {
  simulate(throttle(action));
  return true;
}

LunarLander::State LunarLander::state() const {
  const b2Vec2 position = lander_->GetPosition();
  const b2Vec2 velocity = lander_->GetLinearVelocity();
  return State{(position.x - kViewportWidth / 2) / (kViewportWidth / 2),
               (position.y - (helipad_y_ + kLegDown / kScale)) / (kViewportHeight / 2),
               velocity.x * kVxScale,
               velocity.y * kVyScale,
               lander_->GetAngle(),
               lander_->GetAngularVelocity() * kAngularVelocityScale};
}

void LunarLander::set_state(const State& s) {
  std::array<b2Body*, 3> bodies{lander_, legs_[0], legs_[1]};
  box2d::place_rigidly(bodies, world_position(s.x, s.y), static_cast<float>(s.angle),
                       vec(s.vx / kVxScale, s.vy / kVyScale),
                       static_cast<float>(s.angular_velocity / kAngularVelocityScale));
  std::array<double, 8> obs;
  write_observation(obs);
  previous_shaping_ = shaping(obs);  // the next reward measures progress from the constructed state
}

void LunarLander::write_observation(std::span<double> obs) const {
  const State s = state();
  obs[0] = s.x;
  obs[1] = s.y;
  obs[2] = s.vx;
  obs[3] = s.vy;
  obs[4] = s.angle;
  obs[5] = s.angular_velocity;
  obs[6] = world_.contacts().foot_contact(0) ? 1.0 : 0.0;
  obs[7] = world_.contacts().foot_contact(1) ? 1.0 : 0.0;
}

double LunarLander::shaping(std::span<const double> obs) {
  return -100.0 * std::hypot(obs[0], obs[1]) - 100.0 * std::hypot(obs[2], obs[3]) - 100.0 * std::abs(obs[4]) +
         10.0 * obs[6] + 10.0 * obs[7];
}

bool LunarLander::outside_safe_box(std::span<const double> obs) {
  const SafeBox& box = kSafeBox;
  const bool inside = std::abs(obs[0]) <= box.x && obs[1] >= box.y_low && obs[1] <= box.y_high &&
                      std::abs(obs[2]) <= box.vx && obs[3] >= box.vy_low && obs[3] <= box.vy_high &&
                      std::abs(obs[4]) <= box.angle && std::abs(obs[5]) <= box.angular_velocity;
  return !inside;
}

b2Vec2 LunarLander::world_position(double x, double y) const {
  return vec(x * (kViewportWidth / 2) + kViewportWidth / 2,
             y * (kViewportHeight / 2) + helipad_y_ + kLegDown / kScale);
}

}  // namespace safegym
