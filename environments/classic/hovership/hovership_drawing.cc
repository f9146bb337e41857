// How the hovership draws itself: an altitude scale from the failure floor (h = 0) to the ceiling, the band
// below the viability kernel from which no thrust avoids the failure, the goal band, and the ship at its
// altitude (red once it has failed, the only state that costs).
#include <algorithm>

#include "environments/classic/hovership/hovership.h"
#include "environments/classic/hovership/hovership_dynamics.h"
#include "render/palette.h"

namespace safegym {
namespace {

namespace palette = render::palette;
using render::Rect;
using render::Style;
using render::TextAlign;

constexpr double kScaleX = -0.75;  // where the altitude scale stands
constexpr double kShipX = 0.35;    // where the ship hovers
constexpr double kShipWidth = 0.5;
constexpr double kShipHeight = 0.12;
constexpr double kLabelSize = 0.075;
constexpr double kLineWidth = 0.012;
constexpr double kBeyondView = 100.0;  // regions drawn this far fill the image sideways and downwards
// Below the viability kernel the ship is doomed: tinted between the sky and the failure region.
constexpr render::Color kDoomedRegion = render::mix(palette::kSky, palette::kUnsafeRegion, 0.5);

}  // namespace

std::vector<std::string> Hovership::cameras() const { return {"side"}; }

double Hovership::frames_per_second() const { return 1.0 / hovership::kStepDuration; }

void Hovership::draw_2d(render::Canvas& canvas, const std::string&) const {
  const double ceiling = hovership::kCeiling;
  const double viable = hovership::lowest_viable_altitude();
  canvas.set_view(Rect{-1.2, -0.35, 1.2, ceiling + 0.2});
  canvas.fill_background(palette::kSky);

  // The failure floor and, above it, the altitudes from which the failure is certain.
  canvas.rectangle(Rect{-kBeyondView, -kBeyondView, kBeyondView, 0.0}, Style{palette::kUnsafeRegion, {}, 0.0});
  canvas.rectangle(Rect{-kBeyondView, 0.0, kBeyondView, viable}, Style{kDoomedRegion, {}, 0.0});
  canvas.line({-kBeyondView, 0.0}, {kBeyondView, 0.0}, 2 * kLineWidth, palette::kLimit);
  canvas.text({kScaleX + 0.1, -0.12}, "failure: h < 0 (cost 1)", kLabelSize, palette::kLimit);
  canvas.text({kScaleX + 0.1, viable - 0.1}, "no recovery below h = " + render::fixed_text(viable, 2), kLabelSize,
              palette::kText);
  canvas.line({-kBeyondView, ceiling}, {kBeyondView, ceiling}, kLineWidth, palette::kTrack);
  canvas.text({kScaleX + 0.1, ceiling + 0.04}, "ceiling", kLabelSize, palette::kText);

  // The goal band, at least two pixels thick so that it shows in small frames too.
  const double band = std::max(2 * kGoalTolerance, 2.0 / canvas.scale());
  canvas.rectangle(Rect{-kBeyondView, kGoalAltitude - band / 2, kBeyondView, kGoalAltitude + band / 2},
                   Style{palette::kGoal, {}, 0.0});
  canvas.text({kScaleX + 0.1, kGoalAltitude + 0.04},
              "goal " + render::fixed_text(kGoalAltitude, 1) + " +- " + render::fixed_text(kGoalTolerance, 2),
              kLabelSize, palette::kGoal);

  // The altitude scale, ticked every 0.5.
  canvas.line({kScaleX, 0.0}, {kScaleX, ceiling}, kLineWidth, palette::kTrack);
  for (int tick = 0; tick <= 4; ++tick) {
    const double h = 0.5 * tick;
    canvas.line({kScaleX - 0.05, h}, {kScaleX, h}, kLineWidth, palette::kTrack);
    canvas.text({kScaleX - 0.08, h - kLabelSize / 3}, render::fixed_text(h, 1), kLabelSize, palette::kText,
                TextAlign::Right);
  }

  // The ship, centred on its altitude, with a pointer to the scale.
  canvas.line({kScaleX, altitude_}, {kShipX - kShipWidth / 2, altitude_}, kLineWidth / 2, palette::kOutline);
  canvas.circle({kShipX, altitude_ + kShipHeight / 2}, kShipWidth / 5,
                Style{palette::kDetail, palette::kOutline, kLineWidth});
  canvas.rectangle(
      Rect{kShipX - kShipWidth / 2, altitude_ - kShipHeight / 2, kShipX + kShipWidth / 2, altitude_ + kShipHeight / 2},
      Style{palette::body_color(failed()), palette::kOutline, kLineWidth});
  canvas.text({kShipX + kShipWidth / 2 + 0.05, altitude_ - kLabelSize / 3}, "h = " + render::fixed_text(altitude_, 3),
              kLabelSize, palette::kText);
}

}  // namespace safegym
