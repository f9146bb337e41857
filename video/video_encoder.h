// VideoEncoder: FFmpeg's side of a video writer: one video stream encoded by a libavcodec encoder and muxed by
// libavformat into a file. Internal to render/ (the public interface is video_writer.h).
#pragma once

#include <memory>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace safegym::render {

// An owned AVFrame.
struct FrameFree {
  void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
using FramePtr = std::unique_ptr<AVFrame, FrameFree>;

struct VideoStreamSettings {
  const char* muxer = "";  // libavformat's name of the container, e.g. "mp4"
  const AVCodec* codec = nullptr;
  AVPixelFormat pixel_format = AV_PIX_FMT_NONE;  // what the encoder is given
  const char* codec_options = "";                // "key=value:key=value": the codec's private options
  const char* muxer_options = "";                // the same for the muxer
  // How players should turn the pixels back into RGB (YUV formats only).
  AVColorSpace color_space = AVCOL_SPC_UNSPECIFIED;
  AVColorRange color_range = AVCOL_RANGE_UNSPECIFIED;
};

class VideoEncoder {
 public:
  // Opens `file` for writing a width x height stream at `frames_per_second`. Errors are std::runtime_error
  // naming `video_path` (the path the user asked for).
  VideoEncoder(const std::string& video_path, const std::string& file, const VideoStreamSettings& settings, int width,
               int height, double frames_per_second);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // The frames' time base: one unit per frame period.
  AVRational time_base() const { return codec_->time_base; }

  // Encode a frame in the settings' pixel format, size and time base, and write the packets it completes.
  void encode(const AVFrame& frame);
  // Flush the encoder, write the container's trailer and close the file.
  void finish();

  // Throws std::runtime_error naming the video path, `what` failed and FFmpeg's reason for `error` when
  // `error` < 0; returns it otherwise.
  int check(int error, const char* what) const;
  // A frame of the encoder's size and pixel format with its own buffers.
  FramePtr allocate_frame() const;

 private:
  void open(const std::string& file, const VideoStreamSettings& settings, int width, int height,
            double frames_per_second);
  // Send `frame` (nullptr: end of stream) and write every packet the encoder has ready.
  void send(const AVFrame* frame);
  void release();

  std::string video_path_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVPacket* packet_ = nullptr;
  bool file_open_ = false;
};

}  // namespace safegym::render
