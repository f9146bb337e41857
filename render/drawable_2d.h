// Drawable2D: the Renderable side of a 2-D task. The task derives from Env and Drawable2D and implements
// draw_2d(), painting its current state on a Canvas; Drawable2D owns that canvas, keeps it between frames of
// the same size, and turns it into the requested Image.
#pragma once

#include <memory>
#include <string>

#include "render/canvas.h"
#include <safegym/rendering.h>

namespace safegym::render {

class Drawable2D : public Renderable {
 public:
  ~Drawable2D() override;

 protected:
  Drawable2D();

  // Paint the current state: set the view, then draw. The canvas has the frame's size and holds the previous
  // frame's pixels (paint the background first). Must not change the env's state.
  virtual void draw_2d(Canvas& canvas, const std::string& camera) const = 0;

 private:
  void draw(const std::string& camera, Image& out) final;

  std::unique_ptr<Canvas> canvas_;  // the last frame's canvas, reused while the size stays the same
};

}  // namespace safegym::render
