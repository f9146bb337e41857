// Shared by the rendering tests: what an image contains.
#pragma once

#include <cstddef>
#include <cstdint>
#include <set>

#include <safegym/image.h>

namespace safegym::render_test {

inline std::size_t distinct_colours(const render::Image& image) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
    colours.insert(static_cast<std::uint32_t>(image.pixels[i]) << 16 |
                   static_cast<std::uint32_t>(image.pixels[i + 1]) << 8 | image.pixels[i + 2]);
  }
  return colours.size();
}

// Pixels for which predicate(r, g, b) holds.
template <typename Predicate>
std::size_t count_pixels(const render::Image& image, Predicate predicate) {
  std::size_t count = 0;
  for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
    count += predicate(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]) ? 1 : 0;
  }
  return count;
}

}  // namespace safegym::render_test
