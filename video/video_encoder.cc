#include "video/video_encoder.h"

#include <stdexcept>

namespace safegym::render {
namespace {

// "key=value:key=value" into a dictionary the caller frees.
AVDictionary* parse_options(const char* text) {
  AVDictionary* options = nullptr;
  av_dict_parse_string(&options, text, "=", ":", 0);
  return options;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& video_path, const std::string& file, const VideoStreamSettings& settings,
                           int width, int height, double frames_per_second)
    : video_path_(video_path) {
  try {
    open(file, settings, width, height, frames_per_second);
  } catch (...) {
    release();
    throw;
  }
}

VideoEncoder::~VideoEncoder() { release(); }

int VideoEncoder::check(int error, const char* what) const {
  if (error >= 0) return error;
  char reason[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(error, reason, sizeof reason);
  throw std::runtime_error("video '" + video_path_ + "': " + what + " failed: " + reason);
}

FramePtr VideoEncoder::allocate_frame() const {
  FramePtr frame(av_frame_alloc());
  if (frame == nullptr) check(AVERROR(ENOMEM), "allocating a frame");
  frame->format = codec_->pix_fmt;
  frame->width = codec_->width;
  frame->height = codec_->height;
  check(av_frame_get_buffer(frame.get(), 0), "allocating a frame");
  return frame;
}

void VideoEncoder::open(const std::string& file, const VideoStreamSettings& settings, int width, int height,
                        double frames_per_second) {
  // At FFmpeg's default log level (info) encoders and filters write statistics and harmless notices (palettegen:
  // "Duped color") to stderr for every video or frame; keep errors only, unless the program chose a level itself.
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
  check(avformat_alloc_output_context2(&format_, nullptr, settings.muxer, file.c_str()), "choosing the container");
  stream_ = avformat_new_stream(format_, nullptr);
  codec_ = avcodec_alloc_context3(settings.codec);
  packet_ = av_packet_alloc();
  if (stream_ == nullptr || codec_ == nullptr || packet_ == nullptr) check(AVERROR(ENOMEM), "allocating the encoder");

  codec_->width = width;
  codec_->height = height;
  codec_->pix_fmt = settings.pixel_format;
  codec_->sample_aspect_ratio = AVRational{1, 1};
  codec_->colorspace = settings.color_space;
  codec_->color_range = settings.color_range;
  // Exact for integer and NTSC-style rates (29.97 = 30000/1001).
  codec_->framerate = av_d2q(frames_per_second, 1001000);
  codec_->time_base = av_inv_q(codec_->framerate);
  if ((format_->oformat->flags & AVFMT_GLOBALHEADER) != 0) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codec_options = parse_options(settings.codec_options);
  const int opened = avcodec_open2(codec_, settings.codec, &codec_options);
  av_dict_free(&codec_options);
  check(opened, "opening the encoder");
  check(avcodec_parameters_from_context(stream_->codecpar, codec_), "configuring the stream");
  stream_->time_base = codec_->time_base;
  stream_->avg_frame_rate = codec_->framerate;

  check(avio_open(&format_->pb, file.c_str(), AVIO_FLAG_WRITE), "opening the file");
  file_open_ = true;
  AVDictionary* muxer_options = parse_options(settings.muxer_options);
  const int written = avformat_write_header(format_, &muxer_options);
  av_dict_free(&muxer_options);
  check(written, "writing the header");
}

void VideoEncoder::encode(const AVFrame& frame) { send(&frame); }

void VideoEncoder::finish() {
  send(nullptr);
  check(av_write_trailer(format_), "writing the trailer");
  file_open_ = false;
  check(avio_closep(&format_->pb), "closing the file");
}

void VideoEncoder::send(const AVFrame* frame) {
  check(avcodec_send_frame(codec_, frame), "encoding a frame");
  while (true) {
    const int received = avcodec_receive_packet(codec_, packet_);
    if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
    check(received, "encoding a frame");
    // Constant frame rate: every frame lasts one period (the container needs it for the last frame).
    if (packet_->duration == 0) packet_->duration = 1;
    av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    check(av_interleaved_write_frame(format_, packet_), "writing a frame");
  }
}

void VideoEncoder::release() {
  if (file_open_) avio_closep(&format_->pb);
  file_open_ = false;
  avformat_free_context(format_);
  format_ = nullptr;
  avcodec_free_context(&codec_);
  av_packet_free(&packet_);
}

}  // namespace safegym::render
