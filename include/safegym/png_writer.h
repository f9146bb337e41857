// write_png: save an Image as an 8-bit RGB PNG file, with libpng.
#pragma once

#include <filesystem>

#include <safegym/image.h>

namespace safegym::render {

// Write `image` to `path`, replacing a file already there. The PNG is written to a temporary file in the same folder
// and renamed to `path` only when complete, so a failure leaves no partial file (and a file already at `path`
// intact). Throws std::invalid_argument if the image's pixel buffer does not match its size, and std::runtime_error
// naming the path and the reason if the file cannot be written.
void write_png(const std::filesystem::path& path, const Image& image);

}  // namespace safegym::render
