// Drawing helpers the Box2D tasks share: a body's fixtures in world coordinates and the terrain below a height
// profile.
#pragma once

#include <box2d/box2d.h>

#include <span>

#include "render/canvas.h"

namespace safegym::box2d {

// Paint every polygon fixture of `body` at its current pose.
void draw_body(render::Canvas& canvas, const b2Body& body, const render::Style& style);

// Paint the ground below the profile through (first_x + i * spacing, heights[i]), continued flat beyond its ends.
void draw_terrain(render::Canvas& canvas, std::span<const double> heights, double first_x, double spacing,
                  render::Color color);

}  // namespace safegym::box2d
