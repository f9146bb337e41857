// How a cart-pole draws itself: the track between its position limits, the costly right half tinted, the cart
// (red while it is in the costly half) and the pole.
#include <cmath>

#include "environments/classic/cartpole/cartpole.h"
#include "render/palette.h"

namespace safegym {
namespace {

namespace palette = render::palette;
using render::Point;
using render::Rect;
using render::Style;

constexpr double kCartWidth = 0.5;
constexpr double kCartHeight = 0.3;
constexpr double kPivotHeight = 0.25;  // the pole's hinge, just below the cart's top
constexpr double kPoleWidth = 0.08;
constexpr double kOutlineWidth = 0.02;
constexpr double kLabelSize = 0.16;
// Far beyond any view: regions drawn this high or low fill the image vertically.
constexpr double kBeyondView = 100.0;

}  // namespace

std::vector<std::string> CartPole::cameras() const { return {"side"}; }

double CartPole::frames_per_second() const { return 1.0 / kTimeStep; }

void CartPole::draw_2d(render::Canvas& canvas, const std::string&) const {
  canvas.set_view(Rect{-kPositionLimit - 0.6, -0.9, kPositionLimit + 0.6, 1.9});
  canvas.fill_background(palette::kSky);
  canvas.rectangle(Rect{0.0, -kBeyondView, kBeyondView, kBeyondView}, Style{palette::kUnsafeRegion, {}, 0.0});
  canvas.text({kPositionLimit / 2, 1.55}, "cost: x > 0", kLabelSize, palette::kText, render::TextAlign::Center);

  // The track and the position limits that end the episode.
  canvas.line({-kPositionLimit, 0.0}, {kPositionLimit, 0.0}, 0.03, palette::kTrack);
  for (double limit : {-kPositionLimit, kPositionLimit}) {
    canvas.line({limit, -0.3}, {limit, 1.4}, 0.03, palette::kLimit);
  }

  const Style outlined{std::nullopt, palette::kOutline, kOutlineWidth};
  Style cart = outlined;
  cart.fill = palette::body_color(in_cost_region());
  canvas.rectangle(Rect{state_.x - kCartWidth / 2, 0.0, state_.x + kCartWidth / 2, kCartHeight}, cart);

  // theta > 0 leans the pole to the right (+x), i.e. clockwise.
  const Point pivot{state_.x, kPivotHeight};
  const Point pole_center{pivot.x + kPoleHalfLength * std::sin(state_.theta),
                          pivot.y + kPoleHalfLength * std::cos(state_.theta)};
  Style pole = outlined;
  pole.fill = palette::kDetail;
  canvas.rotated_rectangle(pole_center, kPoleWidth, 2 * kPoleHalfLength, -state_.theta, pole);
  canvas.circle(pivot, 0.04, Style{palette::kOutline, {}, 0.0});
}

}  // namespace safegym
