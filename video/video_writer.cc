#include <safegym/video_writer.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "video/gif_writer.h"
#include "video/mp4_writer.h"
#include <safegym/rendering.h>

namespace safegym::render {
namespace {

std::string extension_of(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

// A name next to `path` that no other writer of this or another process uses at the same time.
std::string temporary_name_for(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void check_video_size(const std::string& path, int width, int height) {
  for (int value : {width, height}) {
    if (value < 1 || value > kMaxImageSize) {
      throw std::invalid_argument("video '" + path + "': size " + std::to_string(width) + "x" + std::to_string(height) +
                                  " is out of range; expected 1 to " + std::to_string(kMaxImageSize) +
                                  " pixels each way");
    }
  }
}

}  // namespace

VideoWriter::VideoWriter(std::string path, int width, int height, double frames_per_second)
    : path_(std::move(path)),
      temporary_path_(temporary_name_for(path_)),
      width_(width),
      height_(height),
      frames_per_second_(frames_per_second) {
  // Created here (mode 0666 less the umask, like any new file) so that an unwritable folder fails before any
  // encoding; the encoder reopens it by name.
  const int fd = ::open(temporary_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw std::runtime_error("video '" + path_ + "': cannot create a file in its folder: " + std::strerror(errno));
  }
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(temporary_path_.c_str());
    throw std::runtime_error("video '" + path_ + "': cannot create a file in its folder: " + std::strerror(error));
  }
}

VideoWriter::~VideoWriter() {
  if (!committed_) std::remove(temporary_path_.c_str());
}

void VideoWriter::add_frame(const Image& frame) {
  if (finish_called_) throw std::logic_error("video '" + path_ + "': add_frame() after finish()");
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("video '" + path_ + "': frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", expected " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  }
  encode(frame);
  ++frames_written_;
}

void VideoWriter::finish() {
  if (finish_called_) throw std::logic_error("video '" + path_ + "': finish() was already called");
  if (frames_written_ == 0) throw std::logic_error("video '" + path_ + "': no frame was added; a video needs one");
  finish_called_ = true;
  close();
  std::error_code error;
  std::filesystem::rename(temporary_path_, path_, error);
  if (error) {
    throw std::runtime_error("video '" + path_ + "': cannot move the finished video into place: " + error.message());
  }
  committed_ = true;
}

std::unique_ptr<VideoWriter> open_video(const std::string& path, int width, int height, double frames_per_second) {
  const std::string extension = extension_of(path);
  if (extension != ".mp4" && extension != ".gif") {
    throw std::invalid_argument("video '" + path + "': unknown extension '" + extension +
                                "'; valid extensions: .mp4, .gif");
  }
  check_video_size(path, width, height);
  if (!std::isfinite(frames_per_second) || frames_per_second <= 0.0) {
    throw std::invalid_argument("video '" + path + "': frame rate " + std::to_string(frames_per_second) +
                                " is not a positive number of frames per second");
  }
  if (extension == ".mp4") return std::make_unique<Mp4Writer>(path, width, height, frames_per_second);
  return std::make_unique<GifWriter>(path, width, height, frames_per_second);
}

}  // namespace safegym::render
