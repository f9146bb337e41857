// write_png: files libpng reads back pixel for pixel; failures leave no file behind.
#include <catch2/catch.hpp>

#include <png.h>
#include <sys/stat.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness_test_support.h"
#include <safegym/png_writer.h>

namespace {

namespace fs = std::filesystem;
using safegym::harness_test::ScratchDir;
using safegym::render::Image;
using safegym::render::write_png;

// Every pixel different from its neighbours, so a swapped row or channel shows.
Image gradient_image(int width, int height) {
  Image image;
  image.resize(width, height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<std::uint8_t>(i * 7 + i / 3);
  return image;
}

// The file decoded by libpng (its simplified API) as 8-bit RGB; fails the test if libpng cannot read it.
Image read_png(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&png, path.c_str()) != 0);
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  REQUIRE(png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) != 0);
  return image;
}

std::vector<fs::path> files_in(const fs::path& directory) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory)) files.push_back(entry.path());
  return files;
}

}  // namespace

TEST_CASE("A written PNG reads back with the same size and pixels", "[render]") {
  const ScratchDir scratch;
  const Image image = gradient_image(37, 21);
  const fs::path path = scratch.path() / "frame.png";
  write_png(path, image);
  const Image read = read_png(path);
  CHECK(read.width == 37);
  CHECK(read.height == 21);
  CHECK(read.pixels == image.pixels);
  CHECK(files_in(scratch.path()) == std::vector<fs::path>{path});  // no temporary file left beside it
}

TEST_CASE("write_png replaces an existing file and gives it the usual permissions", "[render]") {
  const ScratchDir scratch;
  const fs::path path = scratch.path() / "frame.png";
  write_png(path, gradient_image(16, 16));
  const Image second = gradient_image(20, 10);
  const mode_t previous_umask = umask(022);
  write_png(path, second);
  umask(previous_umask);
  CHECK(read_png(path).pixels == second.pixels);
  struct stat status {};
  REQUIRE(stat(path.c_str(), &status) == 0);
  CHECK((status.st_mode & 0777) == 0644);
}

TEST_CASE("An unwritable path throws naming the path and the reason, and leaves no file", "[render]") {
  const ScratchDir scratch;
  const fs::path missing_folder = scratch.path() / "missing" / "frame.png";
  CHECK_THROWS_WITH(write_png(missing_folder, gradient_image(16, 16)),
                    Catch::Contains(missing_folder.string()) && Catch::Contains("No such file or directory"));

  // A folder in the way fails only at the rename, after the PNG was written: the temporary file goes too.
  const fs::path folder = scratch.path() / "taken.png";
  fs::create_directory(folder);
  CHECK_THROWS_AS(write_png(folder, gradient_image(16, 16)), std::runtime_error);
  CHECK(files_in(scratch.path()) == std::vector<fs::path>{folder});
  CHECK(fs::is_empty(folder));
}

TEST_CASE("write_png rejects an image whose pixels do not match its size", "[render]") {
  const ScratchDir scratch;
  Image image = gradient_image(16, 16);
  image.pixels.pop_back();
  const fs::path path = scratch.path() / "frame.png";
  CHECK_THROWS_AS(write_png(path, image), std::invalid_argument);
  CHECK_THROWS_AS(write_png(path, Image{}), std::invalid_argument);
  CHECK(fs::is_empty(scratch.path()));
}
