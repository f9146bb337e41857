#include "video/mp4_writer.h"

#include <cstdint>
#include <stdexcept>

extern "C" {
#include <libswscale/swscale.h>
}

namespace safegym::render {
namespace {

const AVCodec* h264_encoder(const std::string& path) {
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr) {
    throw std::runtime_error("video '" + path + "': this FFmpeg has no libx264 encoder, which MP4 output needs");
  }
  return codec;
}

// Checked before anything is encoded; returns `path` so it can run in the constructor's initializer list.
const std::string& checked_even_size(const std::string& path, int width, int height) {
  if (width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video '" + path + "': MP4 (H.264, yuv420p) needs an even width and height; got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  return path;
}

VideoStreamSettings mp4_settings(const std::string& path) {
  VideoStreamSettings settings;
  settings.muxer = "mp4";
  settings.codec = h264_encoder(path);
  settings.pixel_format = AV_PIX_FMT_YUV420P;
  // Constant quality that keeps thin lines and text sharp; "fast" keeps encoding well ahead of rendering.
  settings.codec_options = "preset=fast:crf=20";
  // The index up front, so a browser can start playing before the whole file has arrived.
  settings.muxer_options = "movflags=+faststart";
  // libswscale's RGB to YUV conversion: BT.601 coefficients, limited range.
  settings.color_space = AVCOL_SPC_SMPTE170M;
  settings.color_range = AVCOL_RANGE_MPEG;
  return settings;
}

}  // namespace

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, double frames_per_second)
    : VideoWriter(checked_even_size(path, width, height), width, height, frames_per_second),
      encoder_(path, temporary_path(), mp4_settings(path), width, height, frames_per_second),
      converter_(sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                                SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr)),
      yuv_(encoder_.allocate_frame()) {
  if (converter_ == nullptr) encoder_.check(AVERROR(ENOMEM), "allocating the RGB to YUV converter");
}

void Mp4Writer::ConverterFree::operator()(SwsContext* converter) const { sws_freeContext(converter); }

void Mp4Writer::encode(const Image& frame) {
  // The encoder may still hold the previous frame's buffers.
  encoder_.check(av_frame_make_writable(yuv_.get()), "allocating a frame");
  const std::uint8_t* rgb_planes[1] = {frame.pixels.data()};
  const int rgb_strides[1] = {3 * frame.width};
  sws_scale(converter_.get(), rgb_planes, rgb_strides, 0, frame.height, yuv_->data, yuv_->linesize);
  yuv_->pts = frame_index();
  encoder_.encode(*yuv_);
}

void Mp4Writer::close() { encoder_.finish(); }

}  // namespace safegym::render
