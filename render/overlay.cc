#include "render/overlay.h"

#include <algorithm>

namespace safegym::render {
namespace {

constexpr double kMinTextSize = 8.0;  // pixels
constexpr double kTextSizePerHeight = 1.0 / 24.0;
constexpr double kBandOpacity = 0.55;

}  // namespace

TextOverlay::TextOverlay() = default;
TextOverlay::~TextOverlay() = default;

void TextOverlay::draw(Image& image, std::span<const std::string> lines) {
  if (lines.empty()) return;
  if (!canvas_ || canvas_->width() != image.width || canvas_->height() != image.height) {
    canvas_ = std::make_unique<Canvas>(image.width, image.height);
  }
  Canvas& canvas = *canvas_;
  canvas.load(image);
  // World units are pixels here, y up from the bottom edge.
  const double width = image.width;
  const double height = image.height;
  canvas.set_view(Rect{0.0, 0.0, width, height});

  const double size = std::max(kMinTextSize, height * kTextSizePerHeight);
  const double line_height = 1.3 * size;
  const double margin = 0.4 * size;
  const double band = 2 * margin + line_height * static_cast<double>(lines.size());
  canvas.rectangle(Rect{0.0, height - band, width, height}, Style{rgb(0, 0, 0), {}, 0.0, kBandOpacity});
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double baseline = height - margin - line_height * static_cast<double>(i) - size;
    canvas.text({margin, baseline}, lines[i], size, rgb(255, 255, 255));
  }
  canvas.copy_to(image);
}

}  // namespace safegym::render
