// TextOverlay: lines of text (e.g. "step 12  return 3.40  cost 1.00") written over a finished frame, top left,
// white on a translucent dark band. It keeps its Cairo surface between frames of the same size.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "render/canvas.h"
#include <safegym/image.h>

namespace safegym::render {

class TextOverlay {
 public:
  TextOverlay();
  ~TextOverlay();

  // Draw `lines` over `image`, one per row from the top; the text height follows the image height.
  void draw(Image& image, std::span<const std::string> lines);

 private:
  std::unique_ptr<Canvas> canvas_;  // reused while the frame size stays the same
};

}  // namespace safegym::render
