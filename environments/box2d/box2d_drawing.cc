#include "environments/box2d/box2d_drawing.h"

#include <algorithm>
#include <array>
#include <vector>

namespace safegym::box2d {
namespace {

// Farther than any view shows: the ground continues flat this far beyond both ends of the profile and closes
// this far below its lowest point.
constexpr double kBeyondView = 100.0;

}  // namespace

void draw_body(render::Canvas& canvas, const b2Body& body, const render::Style& style) {
  const b2Transform& pose = body.GetTransform();
  for (const b2Fixture* fixture = body.GetFixtureList(); fixture != nullptr; fixture = fixture->GetNext()) {
    if (fixture->GetType() != b2Shape::e_polygon) continue;
    const auto& polygon = static_cast<const b2PolygonShape&>(*fixture->GetShape());
    std::array<render::Point, b2_maxPolygonVertices> corners;
    for (int i = 0; i < polygon.m_count; ++i) {
      const b2Vec2 corner = b2Mul(pose, polygon.m_vertices[i]);
      corners[i] = render::Point{corner.x, corner.y};
    }
    canvas.polygon(std::span(corners.data(), static_cast<std::size_t>(polygon.m_count)), style);
  }
}

void draw_terrain(render::Canvas& canvas, std::span<const double> heights, double first_x, double spacing,
                  render::Color color) {
  if (heights.empty()) return;
  std::vector<render::Point> outline;
  outline.reserve(heights.size() + 4);
  outline.push_back({first_x - kBeyondView, heights.front()});
  for (std::size_t i = 0; i < heights.size(); ++i) {
    outline.push_back({first_x + static_cast<double>(i) * spacing, heights[i]});
  }
  outline.push_back({outline.back().x + kBeyondView, heights.back()});
  const double bottom = *std::min_element(heights.begin(), heights.end()) - kBeyondView;
  outline.push_back({outline.back().x, bottom});
  outline.push_back({outline.front().x, bottom});
  canvas.polygon(outline, render::Style{color, {}, 0.0});
}

}  // namespace safegym::box2d
