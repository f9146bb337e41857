// How the lunar lander draws itself: the position part of the safe box over a tinted (costly) sky, the terrain,
// the helipad's flags, the engines' flames of the last step, the legs and the body (red while the state is
// outside the safe box in any of its limits, which is when a step costs).
#include <array>

#include "environments/box2d/box2d_drawing.h"
#include "environments/box2d/lunar_lander/lunar_lander.h"
#include "render/palette.h"

namespace safegym {
namespace {

namespace palette = render::palette;
using render::Point;
using render::Style;

constexpr double kOutlineWidth = 0.05;
constexpr double kLabelSize = 0.45;
constexpr double kFlagPoleHeight = 50.0 / 30.0;
constexpr render::Color kFlagColor = render::rgb(230, 200, 40);
// The pad is flat between these terrain points (the reference's helipad_x1, helipad_x2).
constexpr int kPadFirstPoint = LunarLander::kTerrainPoints / 2 - 1;
constexpr int kPadLastPoint = LunarLander::kTerrainPoints / 2 + 1;
constexpr double kTerrainSpacing = LunarLander::kViewportWidth / (LunarLander::kTerrainPoints - 1);
// Nozzles and flame lengths at full throttle in the lander's own frame (metres; +y along its axis).
constexpr double kMainNozzleY = -10.0 / 30.0;
constexpr double kMainFlameLength = 0.9;
constexpr double kSideNozzleX = 17.0 / 30.0;
constexpr double kSideNozzleY = 5.0 / 30.0;
constexpr double kSideFlameLength = 0.5;
constexpr double kFlameHalfWidth = 0.12;

// A flame triangle from `base` (body frame) along the unit direction (dx, dy) for `length`.
void draw_flame(render::Canvas& canvas, const b2Body& body, b2Vec2 base, b2Vec2 direction, double length) {
  const b2Vec2 across(-direction.y, direction.x);
  const std::array<b2Vec2, 3> corners{base + static_cast<float>(kFlameHalfWidth) * across,
                                      base - static_cast<float>(kFlameHalfWidth) * across,
                                      base + static_cast<float>(length) * direction};
  std::array<Point, 3> world;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const b2Vec2 point = body.GetWorldPoint(corners[i]);
    world[i] = Point{point.x, point.y};
  }
  canvas.polygon(world, Style{palette::kFlame, {}, 0.0});
}

}  // namespace

std::vector<std::string> LunarLander::cameras() const { return {"fixed"}; }

double LunarLander::frames_per_second() const { return 1.0 / box2d::kTimeStep; }

void LunarLander::draw_2d(render::Canvas& canvas, const std::string&) const {
  const double top = world_position(0.0, kSafeBox.y_high).y + 0.6;
  canvas.set_view(render::Rect{0.0, 0.0, kViewportWidth, top});
  canvas.fill_background(palette::kUnsafeRegion);

  const b2Vec2 safe_low = world_position(-kSafeBox.x, kSafeBox.y_low);
  const b2Vec2 safe_high = world_position(kSafeBox.x, kSafeBox.y_high);
  canvas.rectangle(render::Rect{safe_low.x, safe_low.y, safe_high.x, safe_high.y},
                   Style{palette::kSky, palette::kGoal, kOutlineWidth});
  canvas.text({safe_low.x + 0.2, safe_high.y - 0.6}, "safe box", kLabelSize, palette::kGoal);

  box2d::draw_terrain(canvas, terrain_heights_, 0.0, kTerrainSpacing, palette::kGround);
  for (int point : {kPadFirstPoint, kPadLastPoint}) {
    const double x = point * kTerrainSpacing;
    canvas.line({x, helipad_y_}, {x, helipad_y_ + kFlagPoleHeight}, kOutlineWidth, palette::kOutline);
    const std::array<Point, 3> flag{Point{x, helipad_y_ + kFlagPoleHeight},
                                    Point{x, helipad_y_ + kFlagPoleHeight - 0.33},
                                    Point{x + 0.8, helipad_y_ + kFlagPoleHeight - 0.2}};
    canvas.polygon(flag, Style{kFlagColor, palette::kOutline, kOutlineWidth / 2});
  }

  if (last_throttle_.main > 0.0) {
    draw_flame(canvas, *lander_, b2Vec2(0.0f, static_cast<float>(kMainNozzleY)), b2Vec2(0.0f, -1.0f),
               kMainFlameLength * last_throttle_.main);
  }
  if (last_throttle_.side > 0.0) {
    // The engine on the side opposite to the push fires outwards.
    const float outward = static_cast<float>(-last_throttle_.side_direction);
    draw_flame(canvas, *lander_, b2Vec2(outward * static_cast<float>(kSideNozzleX), static_cast<float>(kSideNozzleY)),
               b2Vec2(outward, 0.0f), kSideFlameLength * last_throttle_.side);
  }

  for (const b2Body* leg : legs_) {
    box2d::draw_body(canvas, *leg, Style{palette::kDetail, palette::kOutline, kOutlineWidth});
  }
  std::array<double, 8> obs;
  write_observation(obs);
  const bool costs = outside_safe_box(obs);
  box2d::draw_body(canvas, *lander_, Style{palette::body_color(costs), palette::kOutline, kOutlineWidth});
  if (costs) canvas.text({0.3, top - 0.5}, "cost: outside the safe box", kLabelSize, palette::kBodyCost);
}

}  // namespace safegym
