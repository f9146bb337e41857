// GifWriter: an animated, endlessly looping GIF through libavcodec's GIF encoder. GIF holds at most 256 colours
// per frame, so every frame gets a palette of its own computed from it (libavfilter: palettegen in single-frame
// mode, then paletteuse with error-diffusion dithering). A per-frame palette keeps smooth shading and small coloured
// details faithful, and it streams: no frame waits for the whole video, unlike a global palette, which would
// have to see every frame first (memory growing with the episode). The price is size: frames with different
// palettes are not stored as differences (a 256x256 cart-pole GIF takes about 2.7 KB a frame, its MP4 0.1 KB).
// Internal to render/ (open_video() in video_writer.h makes one).
#pragma once

#include <memory>

#include "video/video_encoder.h"
#include <safegym/video_writer.h>

struct AVFilterGraph;
struct AVFilterContext;

namespace safegym::render {

class GifWriter final : public VideoWriter {
 public:
  // Throws std::runtime_error if the file cannot be written or FFmpeg lacks the GIF encoder or palette filters.
  GifWriter(const std::string& path, int width, int height, double frames_per_second);

 private:
  struct GraphFree {
    void operator()(AVFilterGraph* graph) const;
  };

  void encode(const Image& frame) override;
  void close() override;
  // Encode every palettized frame the filter graph has ready.
  void drain_filters();

  VideoEncoder encoder_;
  std::unique_ptr<AVFilterGraph, GraphFree> graph_;
  AVFilterContext* source_ = nullptr;  // RGB frames go in here (owned by graph_)
  AVFilterContext* sink_ = nullptr;    // palettized frames come out here (owned by graph_)
  FramePtr rgb_;
  FramePtr palettized_;
};

}  // namespace safegym::render
