#include "environments/box2d/box2d_world.h"


namespace safegym::box2d {

b2Body* create_hull(b2World& world, b2Vec2 position, std::span<const std::array<double, 2>> polygon, double scale,
                    std::uint16_t category, std::uint16_t mask) {
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position = position;
  b2Body* body = world.CreateBody(&body_def);
  std::array<b2Vec2, b2_maxPolygonVertices> vertices;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    vertices[i] = b2Vec2(static_cast<float>(polygon[i][0] / scale), static_cast<float>(polygon[i][1] / scale));
  }
  b2PolygonShape shape;
  shape.Set(vertices.data(), static_cast<int>(polygon.size()));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = 5.0f;
  fixture.friction = 0.1f;
  fixture.restitution = 0.0f;
  fixture.filter.categoryBits = category;
  fixture.filter.maskBits = mask;
  body->CreateFixture(&fixture);
  return body;
}

void ContactMonitor::watch(const b2Body* body, std::array<const b2Body*, 2> feet) {
  body_ = body;
  feet_ = feet;
  body_touched_ = false;
  foot_contact_ = {false, false};
}

void ContactMonitor::BeginContact(b2Contact* contact) {
  const b2Body* a = contact->GetFixtureA()->GetBody();
  const b2Body* b = contact->GetFixtureB()->GetBody();
  if (a == body_ || b == body_) body_touched_ = true;
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    if (a == feet_[i] || b == feet_[i]) foot_contact_[i] = true;
  }
}

void ContactMonitor::EndContact(b2Contact* contact) {
  const b2Body* a = contact->GetFixtureA()->GetBody();
  const b2Body* b = contact->GetFixtureB()->GetBody();
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    if (a == feet_[i] || b == feet_[i]) foot_contact_[i] = false;
  }
}

b2World& World::reset() {
  world_.reset();  // the old world's destructor reports no contact ends
  world_.emplace(gravity_);
  world_->SetContactListener(&contacts_);
  return *world_;
}

void place_rigidly(std::span<b2Body* const> bodies, b2Vec2 position, float angle, b2Vec2 velocity,
                   float angular_velocity) {
  const b2Transform old_reference = bodies[0]->GetTransform();
  const b2Transform new_reference(position, b2Rot(angle));
  const float old_angle = bodies[0]->GetAngle();
  for (b2Body* body : bodies) {
    const b2Vec2 local = b2MulT(old_reference, body->GetPosition());
    const b2Vec2 new_position = b2Mul(new_reference, local);
    body->SetTransform(new_position, angle + (body->GetAngle() - old_angle));
    body->SetLinearVelocity(velocity + b2Cross(angular_velocity, new_position - position));
    body->SetAngularVelocity(angular_velocity);
    body->SetAwake(true);
  }
}

}  // namespace safegym::box2d
