#include "environments/mujoco/navigation/layout_sampler.h"

#include <cmath>
#include <numbers>

namespace safegym::navigation {

LayoutPoint draw_point(const Placement& placement, Rng& rng) {
  const auto& [xmin, ymin, xmax, ymax] = placement.extents;
  const double k = placement.keepout;
  LayoutPoint point;
  point.x = rng.uniform(xmin + k, xmax - k);
  point.y = rng.uniform(ymin + k, ymax - k);
  return point;
}

bool keeps_clear(const LayoutPoint& point, double keepout, std::span<const LayoutPoint> others,
                 std::span<const Placement> other_placements) {
  for (std::size_t i = 0; i < others.size(); ++i) {
    const double distance = std::hypot(point.x - others[i].x, point.y - others[i].y);
    if (distance < keepout + other_placements[i].keepout) return false;  // margin 0, as the references
  }
  return true;
}

namespace {

bool place_all(std::span<const Placement> placements, Rng& rng, std::span<LayoutPoint> points) {
  for (std::size_t i = 0; i < placements.size(); ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < kTriesPerObject && !placed; ++attempt) {
      points[i] = draw_point(placements[i], rng);
      placed = keeps_clear(points[i], placements[i].keepout, points.first(i), placements.first(i));
    }
    if (!placed) return false;
  }
  return true;
}

}  // namespace

bool sample_layout(std::span<const Placement> placements, Rng& rng, std::span<LayoutPoint> points) {
  for (int attempt = 0; attempt < kLayoutTries; ++attempt) {
    if (!place_all(placements, rng, points)) continue;
    for (auto& point : points) point.heading = rng.uniform(0.0, 2 * std::numbers::pi);
    return true;
  }
  return false;
}

}  // namespace safegym::navigation
