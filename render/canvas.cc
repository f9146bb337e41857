#include "render/canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace safegym::render {
namespace {

void set_source(cairo_t* cairo, Color color, double opacity = 1.0) {
  cairo_set_source_rgba(cairo, color.r, color.g, color.b, opacity);
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

std::string fixed_text(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("Canvas: size " + size_text(width, height) + " is not positive");
  }
  // RGB24: one native-endian 32-bit word per pixel, 0x00RRGGBB (the top byte is unused).
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_ = cairo_create(surface_);
  if (cairo_status(cairo_) != CAIRO_STATUS_SUCCESS) {
    const std::string reason = cairo_status_to_string(cairo_status(cairo_));
    cairo_destroy(cairo_);
    cairo_surface_destroy(surface_);
    throw std::runtime_error("Canvas: cannot create a " + size_text(width, height) + " Cairo surface: " + reason);
  }
  // Unhinted glyph outlines: text is placed exactly where asked whatever the scale.
  cairo_font_options_t* font_options = cairo_font_options_create();
  cairo_font_options_set_hint_style(font_options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(font_options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(font_options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cairo_, font_options);
  cairo_font_options_destroy(font_options);
  cairo_select_font_face(cairo_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cairo_, CAIRO_LINE_CAP_ROUND);
  set_view(Rect{0.0, 0.0, static_cast<double>(width), static_cast<double>(height)});
}

Canvas::~Canvas() {
  cairo_destroy(cairo_);
  cairo_surface_destroy(surface_);
}

void Canvas::set_view(const Rect& view) {
  const double view_width = view.x_max - view.x_min;
  const double view_height = view.y_max - view.y_min;
  if (!(view_width > 0.0) || !(view_height > 0.0)) {
    throw std::invalid_argument("Canvas: view [" + std::to_string(view.x_min) + ", " + std::to_string(view.x_max) +
                                "] x [" + std::to_string(view.y_min) + ", " + std::to_string(view.y_max) +
                                "] is empty; expected x_min < x_max and y_min < y_max");
  }
  scale_ = std::min(width_ / view_width, height_ / view_height);
  // Centre the view; device y grows downwards, so world y_max maps to the top of the centred band.
  offset_x_ = 0.5 * (width_ - view_width * scale_) - view.x_min * scale_;
  offset_y_ = 0.5 * (height_ - view_height * scale_) + view.y_max * scale_;
  apply_view();
}

void Canvas::apply_view() {
  cairo_matrix_t world_to_device;
  cairo_matrix_init(&world_to_device, scale_, 0.0, 0.0, -scale_, offset_x_, offset_y_);
  cairo_set_matrix(cairo_, &world_to_device);
}

void Canvas::fill_background(Color color) {
  set_source(cairo_, color);
  cairo_paint(cairo_);
}

void Canvas::paint_path(const Style& style) {
  if (style.fill) {
    set_source(cairo_, *style.fill, style.opacity);
    cairo_fill_preserve(cairo_);
  }
  if (style.outline && style.outline_width > 0.0) {
    set_source(cairo_, *style.outline, style.opacity);
    cairo_set_line_width(cairo_, style.outline_width);
    cairo_stroke_preserve(cairo_);
  }
  cairo_new_path(cairo_);
}

void Canvas::rectangle(const Rect& rect, const Style& style) {
  cairo_rectangle(cairo_, rect.x_min, rect.y_min, rect.x_max - rect.x_min, rect.y_max - rect.y_min);
  paint_path(style);
}

void Canvas::rotated_rectangle(Point center, double width, double height, double angle, const Style& style) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double hw = 0.5 * width;
  const double hh = 0.5 * height;
  const Point corners[4] = {{center.x - c * hw + s * hh, center.y - s * hw - c * hh},
                            {center.x + c * hw + s * hh, center.y + s * hw - c * hh},
                            {center.x + c * hw - s * hh, center.y + s * hw + c * hh},
                            {center.x - c * hw - s * hh, center.y - s * hw + c * hh}};
  polygon(corners, style);
}

void Canvas::circle(Point center, double radius, const Style& style) {
  cairo_new_sub_path(cairo_);
  cairo_arc(cairo_, center.x, center.y, radius, 0.0, 2.0 * M_PI);
  paint_path(style);
}

void Canvas::sector(Point center, double radius, double from, double to, const Style& style) {
  cairo_move_to(cairo_, center.x, center.y);
  cairo_arc(cairo_, center.x, center.y, radius, from, to);
  cairo_close_path(cairo_);
  paint_path(style);
}

void Canvas::polygon(std::span<const Point> corners, const Style& style) {
  if (corners.empty()) return;
  cairo_move_to(cairo_, corners[0].x, corners[0].y);
  for (const Point& corner : corners.subspan(1)) cairo_line_to(cairo_, corner.x, corner.y);
  cairo_close_path(cairo_);
  paint_path(style);
}

void Canvas::line(Point from, Point to, double width, Color color) {
  const Point points[2] = {from, to};
  polyline(points, width, color);
}

void Canvas::polyline(std::span<const Point> points, double width, Color color) {
  if (points.empty()) return;
  cairo_move_to(cairo_, points[0].x, points[0].y);
  for (const Point& point : points.subspan(1)) cairo_line_to(cairo_, point.x, point.y);
  set_source(cairo_, color);
  cairo_set_line_width(cairo_, width);
  cairo_stroke(cairo_);
}

void Canvas::text(Point anchor, const std::string& text, double size, Color color, TextAlign align) {
  // Glyphs are drawn in device space (y down), so the world's flipped y axis does not mirror them.
  double x = anchor.x;
  double y = anchor.y;
  cairo_user_to_device(cairo_, &x, &y);
  cairo_identity_matrix(cairo_);
  cairo_set_font_size(cairo_, size * scale_);
  if (align != TextAlign::Left) {
    cairo_text_extents_t extents;
    cairo_text_extents(cairo_, text.c_str(), &extents);
    x -= align == TextAlign::Center ? 0.5 * extents.x_advance : extents.x_advance;
  }
  cairo_move_to(cairo_, x, y);
  set_source(cairo_, color);
  cairo_show_text(cairo_, text.c_str());
  cairo_new_path(cairo_);
  apply_view();
}

void Canvas::load(const Image& image) {
  if (image.width != width_ || image.height != height_) {
    throw std::invalid_argument("Canvas: cannot load a " + size_text(image.width, image.height) + " image into a " +
                                size_text(width_, height_) + " canvas");
  }
  cairo_surface_flush(surface_);
  unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int row = 0; row < height_; ++row) {
    const std::uint8_t* source = image.pixels.data() + static_cast<std::size_t>(row) * width_ * 3;
    unsigned char* target = data + static_cast<std::size_t>(row) * stride;
    for (int column = 0; column < width_; ++column, source += 3) {
      const std::uint32_t word = (std::uint32_t{source[0]} << 16) | (std::uint32_t{source[1]} << 8) | source[2];
      std::memcpy(target + 4 * column, &word, sizeof word);
    }
  }
  cairo_surface_mark_dirty(surface_);
}

void Canvas::copy_to(Image& out) {
  cairo_surface_flush(surface_);
  out.resize(width_, height_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int row = 0; row < height_; ++row) {
    const unsigned char* source = data + static_cast<std::size_t>(row) * stride;
    std::uint8_t* target = out.pixels.data() + static_cast<std::size_t>(row) * width_ * 3;
    for (int column = 0; column < width_; ++column, target += 3) {
      std::uint32_t word;
      std::memcpy(&word, source + 4 * column, sizeof word);
      target[0] = static_cast<std::uint8_t>(word >> 16);
      target[1] = static_cast<std::uint8_t>(word >> 8);
      target[2] = static_cast<std::uint8_t>(word);
    }
  }
}

}  // namespace safegym::render
