// Mp4Writer: an MP4 file of H.264 video (libx264 through libavcodec), RGB frames converted to yuv420p by
// libswscale. 4:2:0 chroma covers 2x2 pixel blocks, so width and height must be even. Internal to render/
// (open_video() in video_writer.h makes one).
#pragma once

#include <memory>

#include "video/video_encoder.h"
#include <safegym/video_writer.h>

struct SwsContext;

namespace safegym::render {

class Mp4Writer final : public VideoWriter {
 public:
  // Throws std::invalid_argument for an odd width or height, std::runtime_error if libx264 is missing or the
  // file cannot be written.
  Mp4Writer(const std::string& path, int width, int height, double frames_per_second);

 private:
  struct ConverterFree {
    void operator()(SwsContext* converter) const;
  };

  void encode(const Image& frame) override;
  void close() override;

  VideoEncoder encoder_;
  std::unique_ptr<SwsContext, ConverterFree> converter_;  // RGB24 to yuv420p
  FramePtr yuv_;
};

}  // namespace safegym::render
