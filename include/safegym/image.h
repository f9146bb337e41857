// Image: an 8-bit RGB picture, the output of every renderer and the input of the PNG and video writers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace safegym::render {

struct Image {
  int width = 0;
  int height = 0;
  // Rows top to bottom, each `width` pixels of R, G, B: width * height * 3 bytes.
  std::vector<std::uint8_t> pixels;

  // Size the buffer for width x height (contents unspecified); reuses the allocation when it fits.
  void resize(int new_width, int new_height) {
    width = new_width;
    height = new_height;
    pixels.resize(static_cast<std::size_t>(new_width) * static_cast<std::size_t>(new_height) * 3);
  }
};

}  // namespace safegym::render
