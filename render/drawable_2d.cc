#include "render/drawable_2d.h"

namespace safegym::render {

Drawable2D::Drawable2D() = default;
Drawable2D::~Drawable2D() = default;

void Drawable2D::draw(const std::string& camera, Image& out) {
  if (!canvas_ || canvas_->width() != out.width || canvas_->height() != out.height) {
    canvas_ = std::make_unique<Canvas>(out.width, out.height);
  }
  draw_2d(*canvas_, camera);
  canvas_->copy_to(out);
}

}  // namespace safegym::render
