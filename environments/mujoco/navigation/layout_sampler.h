// Rejection sampling of navigation layouts (spec/navigation.md §2): objects are placed in order, each with up to
// 100 uniform draws in the placement rectangle shrunk by its own keepout, accepted when its distance to every
// object already placed is at least the sum of the two keepouts; if one object fails, the whole layout is redrawn,
// up to 10000 times. Every object then gets a uniform heading in [0, 2 pi).
#pragma once

#include <array>
#include <span>

#include <safegym/rng.h>

namespace safegym::navigation {

// xmin, ymin, xmax, ymax.
using Extents = std::array<double, 4>;

struct Placement {
  double keepout = 0.0;
  Extents extents{};
};

struct LayoutPoint {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

inline constexpr int kTriesPerObject = 100;
inline constexpr int kLayoutTries = 10000;

// Fill `points` (one per placement, same order) from `rng`. Returns false if no layout was found in kLayoutTries.
bool sample_layout(std::span<const Placement> placements, Rng& rng, std::span<LayoutPoint> points);

// A uniform point of the rectangle shrunk by `keepout`.
LayoutPoint draw_point(const Placement& placement, Rng& rng);

// Whether `point` with `keepout` keeps clear of every point in `others` (with their keepouts in `other_placements`).
bool keeps_clear(const LayoutPoint& point, double keepout, std::span<const LayoutPoint> others,
                 std::span<const Placement> other_placements);

}  // namespace safegym::navigation
