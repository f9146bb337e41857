#include <safegym/png_writer.h>

#include <fcntl.h>
#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace safegym::render {
namespace {

// libpng reports an error through a callback that must not return: it records the message here and jumps back into
// encode_png.
struct PngError {
  char message[200] = "";
};

[[noreturn]] void record_png_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof(error->message), "libpng: %s", message);
  png_longjmp(png, 1);
}

void ignore_png_warning(png_structp, png_const_charp) {}

// libpng's own writer reports a failed fwrite as "Write Error"; these name the system's error (a full disk, EIO).
void write_to_file(png_structp png, png_bytep data, png_size_t length) {
  if (std::fwrite(data, 1, length, static_cast<std::FILE*>(png_get_io_ptr(png))) != length) {
    png_error(png, std::strerror(errno));
  }
}

void flush_file(png_structp png) {
  if (std::fflush(static_cast<std::FILE*>(png_get_io_ptr(png))) != 0) png_error(png, std::strerror(errno));
}

// Encode `image` into `file`; false with `error` set on failure. longjmp skips destructors, so only trivially
// destructible objects live in this function.
bool encode_png(std::FILE* file, const Image& image, PngError& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, record_png_error, ignore_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(error.message, sizeof(error.message), "libpng is out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, file, write_to_file, flush_file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 3;
  for (int row = 0; row < image.height; ++row) png_write_row(png, image.pixels.data() + row * row_bytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

void check_image(const std::filesystem::path& path, const Image& image) {
  const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3;
  if (image.width < 1 || image.height < 1 || image.pixels.size() != expected) {
    throw std::invalid_argument("write_png '" + path.string() + "': an image of " + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + " needs at least 1x1 pixels and " +
                                std::to_string(expected) + " bytes of pixels; it has " +
                                std::to_string(image.pixels.size()));
  }
}

// A name no other writer (thread or process) uses: hidden, beside `path`, with the process id and a counter.
std::filesystem::path temporary_path_beside(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::string name = path.filename().string();
  name += ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter.fetch_add(1));
  return path.parent_path() / ("." + name);
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
  check_image(path, image);
  const auto fail = [&](const std::string& reason) {
    throw std::runtime_error("write_png: cannot write '" + path.string() + "': " + reason);
  };

  const std::filesystem::path temporary = temporary_path_beside(path);
  // open() rather than mkstemp(): the file gets the usual permissions (0666 less the umask), not 0600.
  const int descriptor = open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (descriptor < 0) fail(std::strerror(errno));
  const auto fail_and_remove = [&](const std::string& reason) {
    std::remove(temporary.c_str());
    fail(reason);
  };
  std::FILE* file = fdopen(descriptor, "wb");
  if (!file) {
    const int error = errno;
    close(descriptor);
    fail_and_remove(std::strerror(error));
  }

  PngError png_error;
  const bool encoded = encode_png(file, image, png_error);
  // Buffered data reaches the disk at fclose, where a full disk shows.
  const bool closed = std::fclose(file) == 0;
  const int close_error = errno;
  if (!encoded) fail_and_remove(png_error.message);
  if (!closed) fail_and_remove(std::strerror(close_error));

  std::error_code rename_error;
  std::filesystem::rename(temporary, path, rename_error);
  if (rename_error) fail_and_remove(rename_error.message());
}

}  // namespace safegym::render
