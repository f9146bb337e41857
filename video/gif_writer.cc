#include "video/gif_writer.h"

#include <cstring>
#include <stdexcept>

extern "C" {
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavutil/opt.h>
}

namespace safegym::render {
namespace {

// Error-diffusion dithering (Sierra-2-4A, FFmpeg's default) smooths shaded gradients, and a colour that is in
// the palette comes out exact, so the flat colours of the 2-D scenes stay as drawn (ordered dithering would
// perturb them). No transparent palette entry: frames are opaque.
constexpr const char* kPaletteFilters =
    "split[for_palette][for_mapping];"
    "[for_palette]palettegen=stats_mode=single:reserve_transparent=0[palette];"
    "[for_mapping][palette]paletteuse=new=1:dither=sierra2_4a";

const AVCodec* gif_encoder(const std::string& path) {
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_GIF);
  if (codec == nullptr) throw std::runtime_error("video '" + path + "': this FFmpeg has no GIF encoder");
  return codec;
}

VideoStreamSettings gif_settings(const std::string& path) {
  VideoStreamSettings settings;
  settings.muxer = "gif";
  settings.codec = gif_encoder(path);
  settings.pixel_format = AV_PIX_FMT_PAL8;
  settings.muxer_options = "loop=0";  // repeat forever
  return settings;
}

struct InOutFree {
  void operator()(AVFilterInOut* list) const { avfilter_inout_free(&list); }
};
using InOutPtr = std::unique_ptr<AVFilterInOut, InOutFree>;

// A named end of the filter description, attached to pad 0 of `filter`.
InOutPtr graph_end(const char* name, AVFilterContext* filter) {
  InOutPtr end(avfilter_inout_alloc());
  if (end == nullptr) return end;
  end->name = av_strdup(name);
  end->filter_ctx = filter;
  end->pad_idx = 0;
  end->next = nullptr;
  return end;
}

}  // namespace

void GifWriter::GraphFree::operator()(AVFilterGraph* graph) const { avfilter_graph_free(&graph); }

GifWriter::GifWriter(const std::string& path, int width, int height, double frames_per_second)
    : VideoWriter(path, width, height, frames_per_second),
      encoder_(path, temporary_path(), gif_settings(path), width, height, frames_per_second),
      graph_(avfilter_graph_alloc()),
      rgb_(av_frame_alloc()),
      palettized_(av_frame_alloc()) {
  if (graph_ == nullptr || rgb_ == nullptr || palettized_ == nullptr) {
    encoder_.check(AVERROR(ENOMEM), "allocating the palette filters");
  }
  const AVRational time_base = encoder_.time_base();
  const std::string source_arguments = "video_size=" + std::to_string(width) + "x" + std::to_string(height) +
                                       ":pix_fmt=" + std::to_string(AV_PIX_FMT_RGB24) +
                                       ":time_base=" + std::to_string(time_base.num) + "/" +
                                       std::to_string(time_base.den) + ":pixel_aspect=1/1";
  encoder_.check(avfilter_graph_create_filter(&source_, avfilter_get_by_name("buffer"), "frames",
                                              source_arguments.c_str(), nullptr, graph_.get()),
                 "creating the filters' input");
  encoder_.check(avfilter_graph_create_filter(&sink_, avfilter_get_by_name("buffersink"), "palettized", nullptr,
                                              nullptr, graph_.get()),
                 "creating the filters' output");
  const AVPixelFormat sink_formats[] = {AV_PIX_FMT_PAL8, AV_PIX_FMT_NONE};
  encoder_.check(av_opt_set_int_list(sink_, "pix_fmts", sink_formats, AV_PIX_FMT_NONE, AV_OPT_SEARCH_CHILDREN),
                 "configuring the filters' output");
  // The description's open input is fed by `source_`, its open output feeds `sink_`.
  InOutPtr description_inputs = graph_end("out", sink_);
  InOutPtr description_outputs = graph_end("in", source_);
  if (description_inputs == nullptr || description_outputs == nullptr) {
    encoder_.check(AVERROR(ENOMEM), "allocating the palette filters");
  }
  const std::string description = std::string("[in]") + kPaletteFilters + "[out]";
  AVFilterInOut* inputs = description_inputs.release();
  AVFilterInOut* outputs = description_outputs.release();
  const int parsed = avfilter_graph_parse_ptr(graph_.get(), description.c_str(), &inputs, &outputs, nullptr);
  avfilter_inout_free(&inputs);
  avfilter_inout_free(&outputs);
  encoder_.check(parsed, "building the palette filters");
  encoder_.check(avfilter_graph_config(graph_.get(), nullptr), "configuring the palette filters");

  rgb_->format = AV_PIX_FMT_RGB24;
  rgb_->width = width;
  rgb_->height = height;
  encoder_.check(av_frame_get_buffer(rgb_.get(), 0), "allocating a frame");
}

void GifWriter::encode(const Image& frame) {
  // The filters may still hold the previous frame's buffers.
  encoder_.check(av_frame_make_writable(rgb_.get()), "allocating a frame");
  const std::size_t row_bytes = static_cast<std::size_t>(frame.width) * 3;
  for (int row = 0; row < frame.height; ++row) {
    std::memcpy(rgb_->data[0] + static_cast<std::ptrdiff_t>(row) * rgb_->linesize[0],
                frame.pixels.data() + row * row_bytes, row_bytes);
  }
  rgb_->pts = frame_index();
  encoder_.check(av_buffersrc_add_frame_flags(source_, rgb_.get(), AV_BUFFERSRC_FLAG_KEEP_REF), "computing a palette");
  drain_filters();
}

void GifWriter::drain_filters() {
  while (true) {
    const int received = av_buffersink_get_frame(sink_, palettized_.get());
    if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
    encoder_.check(received, "computing a palette");
    palettized_->pts = av_rescale_q(palettized_->pts, av_buffersink_get_time_base(sink_), encoder_.time_base());
    encoder_.encode(*palettized_);
    av_frame_unref(palettized_.get());
  }
}

void GifWriter::close() {
  encoder_.check(av_buffersrc_add_frame_flags(source_, nullptr, 0), "computing a palette");
  drain_filters();
  encoder_.finish();
}

}  // namespace safegym::render
