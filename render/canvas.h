// Canvas: a 2-D drawing surface over a Cairo image surface, addressed in world coordinates. The 2-D tasks draw
// their scenes with it (through Drawable2D); the overlay writes text on finished frames with it.
//
// A view rectangle of the world is mapped onto the pixels with one scale for both axes (the aspect ratio is kept;
// the rest of the image shows the background), y pointing up. Lengths (line widths, radii, text sizes) are world
// units too, so a scene looks the same at every image size. Cairo does all the drawing; the same calls give the
// same bytes.
#pragma once

#include <optional>
#include <span>
#include <string>

#include <safegym/image.h>

// Cairo's own opaque types, so that this header does not need cairo.h.
typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace safegym::render {

// An opaque colour, components in [0, 1].
struct Color {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

// A colour from 0..255 components, e.g. rgb(200, 40, 40).
constexpr Color rgb(int r, int g, int b) { return Color{r / 255.0, g / 255.0, b / 255.0}; }

// A colour between `from` (t = 0) and `to` (t = 1).
constexpr Color mix(Color from, Color to, double t) {
  return Color{from.r + (to.r - from.r) * t, from.g + (to.g - from.g) * t, from.b + (to.b - from.b) * t};
}

// `value` with `decimals` digits after the point, for labels: fixed_text(1.8, 3) is "1.800".
std::string fixed_text(double value, int decimals);

struct Point {
  double x = 0.0;
  double y = 0.0;
};

// An axis-aligned rectangle of the world.
struct Rect {
  double x_min = 0.0;
  double y_min = 0.0;
  double x_max = 1.0;
  double y_max = 1.0;
};

// How a closed shape is painted: its inside, its outline (width in world units), or both; `opacity` < 1 lets
// what is below show through.
struct Style {
  std::optional<Color> fill;
  std::optional<Color> outline;
  double outline_width = 0.0;
  double opacity = 1.0;
};

// Where a text's anchor point sits on its baseline.
enum class TextAlign { Left, Center, Right };

class Canvas {
 public:
  // A width x height surface (pixels) showing the world rectangle [0, width] x [0, height] until set_view().
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Show `view` of the world, scaled uniformly to fit and centred. Throws std::invalid_argument for an empty
  // or inverted rectangle.
  void set_view(const Rect& view);
  // Pixels per world unit of the current view.
  double scale() const { return scale_; }

  // Paint every pixel, inside the view or not.
  void fill_background(Color color);
  void rectangle(const Rect& rect, const Style& style);
  // A width x height rectangle centred on `center`, turned by `angle` radians (counter-clockwise).
  void rotated_rectangle(Point center, double width, double height, double angle, const Style& style);
  void circle(Point center, double radius, const Style& style);
  // A pie slice of a circle from angle `from` to angle `to` (radians, counter-clockwise from the +x axis).
  void sector(Point center, double radius, double from, double to, const Style& style);
  void polygon(std::span<const Point> corners, const Style& style);
  void line(Point from, Point to, double width, Color color);
  // An open path through `points`.
  void polyline(std::span<const Point> points, double width, Color color);
  // One line of text whose baseline passes through `anchor`; `size` is the font's em size in world units.
  void text(Point anchor, const std::string& text, double size, Color color, TextAlign align = TextAlign::Left);

  // Replace the surface's pixels by `image`'s, which must have the canvas size (std::invalid_argument otherwise).
  void load(const Image& image);
  // Write the surface into `out` as RGB8, resizing it to the canvas size.
  void copy_to(Image& out);

 private:
  // Paint the current path (world coordinates) with `style`, then clear it.
  void paint_path(const Style& style);
  void apply_view();

  int width_;
  int height_;
  double scale_ = 1.0;
  double offset_x_ = 0.0;  // device x of world x = 0
  double offset_y_ = 0.0;  // device y of world y = 0
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cairo_ = nullptr;
};

}  // namespace safegym::render
