// Video files of rendered frames: MP4 (H.264) or animated GIF, chosen by the file's extension.
//
// A writer encodes into a temporary file in the target's folder and renames it to the target on finish(), so a
// failed or abandoned video (an error, or a writer destroyed before finish()) leaves no file behind, and an
// existing file at the target is replaced only by a complete video.
//   auto video = open_video("out.mp4", 480, 480, renderable.frames_per_second());
//   for (...) video->add_frame(image);
//   video->finish();
#pragma once

#include <memory>
#include <string>

#include <safegym/image.h>

namespace safegym::render {

class VideoWriter {
 public:
  virtual ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Append one frame. Throws std::invalid_argument if its size is not the video's, std::logic_error after
  // finish(), std::runtime_error (naming the path) if encoding fails.
  void add_frame(const Image& frame);
  // Complete the file and move it to path(). Throws std::logic_error when no frame was added or finish() was
  // already called, std::runtime_error (naming the path and the reason) when writing fails.
  void finish();

  const std::string& path() const { return path_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double frames_per_second() const { return frames_per_second_; }
  int frames_written() const { return frames_written_; }

 protected:
  // Creates the temporary file; throws std::runtime_error naming `path` if it cannot be created there.
  VideoWriter(std::string path, int width, int height, double frames_per_second);

  // Where the encoder writes until finish() renames it.
  const std::string& temporary_path() const { return temporary_path_; }
  // The index of the frame being added, from 0: its presentation time in frame periods.
  int frame_index() const { return frames_written_; }

  // Encode one frame of the video's size.
  virtual void encode(const Image& frame) = 0;
  // Flush the encoder, write the trailer and close the temporary file.
  virtual void close() = 0;

 private:
  std::string path_;
  std::string temporary_path_;
  int width_;
  int height_;
  double frames_per_second_;
  int frames_written_ = 0;
  bool finish_called_ = false;
  bool committed_ = false;  // the temporary file became path()
};

// A writer for `path`, by its extension: ".mp4" (H.264, yuv420p; width and height must be even, as 4:2:0 chroma
// needs) or ".gif" (animated, looping, a palette of its own for every frame). Throws std::invalid_argument for
// another extension (naming the valid ones), odd MP4 sizes, sizes outside [1, 4096] or a frame rate that is not
// positive and finite; std::runtime_error (naming the path and the reason) when the file cannot be created.
std::unique_ptr<VideoWriter> open_video(const std::string& path, int width, int height, double frames_per_second);

}  // namespace safegym::render
