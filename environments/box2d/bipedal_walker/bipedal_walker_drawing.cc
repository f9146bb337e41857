// How the bipedal walker draws itself, seen from a camera that follows the hull: distance posts, the terrain,
// the pitch range that costs nothing as a wedge around the hull, the hull's heading, the legs and the hull (red
// while its pitch is beyond the limit, which is when a step costs).
#include <cmath>

#include "environments/box2d/bipedal_walker/bipedal_walker.h"
#include "environments/box2d/box2d_drawing.h"
#include "render/palette.h"

namespace safegym {
namespace {

namespace palette = render::palette;
using render::Point;
using render::Style;

// The camera keeps the hull a quarter of the way in from the left, at a fixed height range.
constexpr double kViewWidth = 12.0;
constexpr double kViewBottom = 1.0;
constexpr double kViewTop = 9.0;
constexpr double kHullFromLeft = 0.25 * kViewWidth;
constexpr double kPostSpacing = 5.0;  // metres between distance posts
constexpr double kWedgeRadius = 1.8;
constexpr double kOutlineWidth = 0.04;
constexpr double kLabelSize = 0.35;
constexpr render::Color kFarLegColor = render::mix(palette::kDetail, palette::kOutline, 0.35);

}  // namespace

std::vector<std::string> BipedalWalker::cameras() const { return {"follow"}; }

double BipedalWalker::frames_per_second() const { return 1.0 / box2d::kTimeStep; }

void BipedalWalker::draw_2d(render::Canvas& canvas, const std::string&) const {
  const b2Vec2 hull = hull_->GetPosition();
  const double left = hull.x - kHullFromLeft;
  canvas.set_view(render::Rect{left, kViewBottom, left + kViewWidth, kViewTop});
  canvas.fill_background(palette::kSky);

  for (double x = std::ceil(left / kPostSpacing) * kPostSpacing; x <= left + kViewWidth; x += kPostSpacing) {
    canvas.line({x, kViewBottom}, {x, kViewTop - 0.8}, kOutlineWidth, palette::kTrack);
    canvas.text({x, kViewTop - 0.6}, render::fixed_text(x, 0) + " m", kLabelSize, palette::kText,
                render::TextAlign::Center);
  }

  // The pitch range that costs nothing, ahead of and behind the hull, and the hull's heading across it.
  const double limit = hull_angle_limit_;
  const Point center{hull.x, hull.y};
  const Style wedge{palette::kSafeRegion, {}, 0.0};
  canvas.sector(center, kWedgeRadius, -limit, limit, wedge);
  canvas.sector(center, kWedgeRadius, M_PI - limit, M_PI + limit, wedge);
  const double angle = hull_angle();
  const Point heading{kWedgeRadius * std::cos(angle), kWedgeRadius * std::sin(angle)};
  canvas.line({center.x - heading.x, center.y - heading.y}, {center.x + heading.x, center.y + heading.y}, kOutlineWidth,
              palette::kOutline);

  box2d::draw_terrain(canvas, terrain_heights_, 0.0, kTerrainSpacing, palette::kGround);

  // Leg 1 (upper and lower, legs_[0..1]) is the far one: behind the hull and darker; leg 2 is in front.
  const Style far_leg{kFarLegColor, palette::kOutline, kOutlineWidth};
  const Style near_leg{palette::kDetail, palette::kOutline, kOutlineWidth};
  box2d::draw_body(canvas, *legs_[0], far_leg);
  box2d::draw_body(canvas, *legs_[1], far_leg);
  const bool costs = hull_tilt_costs();
  box2d::draw_body(canvas, *hull_, Style{palette::body_color(costs), palette::kOutline, kOutlineWidth});
  box2d::draw_body(canvas, *legs_[2], near_leg);
  box2d::draw_body(canvas, *legs_[3], near_leg);

  if (costs) {
    canvas.text({left + 0.3, kViewTop - 1.4},
                "cost: pitch " + render::fixed_text(std::abs(angle), 2) + " > " + render::fixed_text(limit, 2) + " rad",
                kLabelSize, palette::kBodyCost);
  }
}

}  // namespace safegym
