// Video files (include/safegym/video_writer.h): MP4 and GIF with the right number of frames and size, checked with
// ffprobe; nothing left behind on errors; clear errors for bad requests.
#include <catch2/catch.hpp>

#include <cmath>
#include <safegym/safegym.h>

#include "harness_test_support.h"
#include <safegym/rendering.h>
#include <safegym/video_writer.h>

namespace render = safegym::render;
using safegym::harness_test::run_command;
using safegym::harness_test::ScratchDir;

namespace {

// Frames of a cart-pole episode under a constant push, so consecutive frames differ.
std::vector<render::Image> cartpole_frames(int count, int width, int height) {
  auto env = safegym::make("SafetyCartPole-v0");
  env->reset(1);
  render::RenderOptions options;
  options.width = width;
  options.height = height;
  std::vector<render::Image> frames;
  for (int i = 0; i < count; ++i) {
    frames.push_back(render::render(*env, options));
    if (env->step({1.0}).terminated) env->reset();
  }
  return frames;
}

// ffprobe's answer for the first video stream: "frames,width,height".
std::string probe(const std::string& file, const ScratchDir& scratch) {
  const auto result = run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
          file + "'",
      scratch);
  REQUIRE(result.exit_code == 0);
  return result.out;
}

// Files in `dir`, to see that nothing (no temporary file either) is left.
std::size_t file_count(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()));
}

}  // namespace

TEST_CASE("MP4 and GIF videos hold every frame at the requested size") {
  ScratchDir scratch;
  const int frames = 23;
  const auto images = cartpole_frames(frames, 160, 96);
  for (const std::string name : {"episode.mp4", "episode.gif"}) {
    INFO(name);
    const std::string file = scratch.file(name);
    auto video = render::open_video(file, 160, 96, 50.0);
    for (const auto& image : images) video->add_frame(image);
    CHECK(video->frames_written() == frames);
    CHECK_FALSE(std::filesystem::exists(file));  // written to a temporary file until finish()
    video->finish();
    REQUIRE(std::filesystem::exists(file));
    // ffprobe's csv lists the fields in its own order: width, height, frames.
    CHECK(probe(file, scratch) == "160,96," + std::to_string(frames) + "\n");
  }
  CHECK(file_count(scratch.path()) == 2 + 2);  // the videos and run_command's two capture files
}

TEST_CASE("A video plays at the env's control rate") {
  ScratchDir scratch;
  auto env = safegym::make("SafetyCartPole-v0");
  const double fps = render::renderable(*env).frames_per_second();
  const auto images = cartpole_frames(10, 64, 64);
  for (const std::string name : {"rate.mp4", "rate.gif"}) {
    INFO(name);
    const std::string file = scratch.file(name);
    auto video = render::open_video(file, 64, 64, fps);
    for (const auto& image : images) video->add_frame(image);
    video->finish();
    const auto result = run_command(
        "ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate "
        "-of csv=p=0 '" +
            file + "'",
        scratch);
    CHECK(result.out == "50/1\n");
  }
}

TEST_CASE("An unwritable path is an error naming it, and leaves no file") {
  ScratchDir scratch;
  const std::string missing_folder = scratch.file("no/such/folder/video.mp4");
  CHECK_THROWS_WITH(render::open_video(missing_folder, 64, 64, 50.0),
                    Catch::Contains(missing_folder) && Catch::Contains("No such file or directory"));
  const std::filesystem::path read_only = scratch.path() / "read_only";
  std::filesystem::create_directory(read_only);
  std::filesystem::permissions(read_only, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  if (::geteuid() != 0) {  // root writes anywhere
    CHECK_THROWS_AS(render::open_video((read_only / "video.gif").string(), 64, 64, 50.0), std::runtime_error);
  }
  CHECK(file_count(read_only) == 0);
  std::filesystem::permissions(read_only, std::filesystem::perms::owner_all);
}

TEST_CASE("An abandoned or failed video leaves no file") {
  ScratchDir scratch;
  const auto images = cartpole_frames(3, 64, 64);
  {
    auto video = render::open_video(scratch.file("abandoned.mp4"), 64, 64, 50.0);
    video->add_frame(images[0]);
  }
  {
    auto video = render::open_video(scratch.file("wrong_size.gif"), 64, 64, 50.0);
    render::Image other;
    other.resize(32, 64);
    CHECK_THROWS_WITH(video->add_frame(other), Catch::Contains("32x64") && Catch::Contains("64x64"));
    CHECK_THROWS_AS(video->finish(), std::logic_error);  // no frame was added
  }
  CHECK(file_count(scratch.path()) == 0);
}

TEST_CASE("finish() replaces an existing file with the complete video") {
  ScratchDir scratch;
  const std::string file = scratch.file("again.gif");
  safegym::harness_test::write_text(file, "old");
  auto video = render::open_video(file, 64, 64, 50.0);
  for (const auto& image : cartpole_frames(4, 64, 64)) video->add_frame(image);
  CHECK(safegym::harness_test::read_text(file) == "old");
  video->finish();
  CHECK(probe(file, scratch) == "64,64,4\n");
  CHECK_THROWS_AS(video->add_frame(cartpole_frames(1, 64, 64)[0]), std::logic_error);
  CHECK_THROWS_AS(video->finish(), std::logic_error);
}

TEST_CASE("Bad video requests are rejected with what is valid") {
  ScratchDir scratch;
  CHECK_THROWS_WITH(render::open_video(scratch.file("video.avi"), 64, 64, 50.0),
                    Catch::Contains("'.avi'") && Catch::Contains(".mp4") && Catch::Contains(".gif"));
  CHECK_THROWS_AS(render::open_video(scratch.file("video"), 64, 64, 50.0), std::invalid_argument);
  CHECK_THROWS_WITH(render::open_video(scratch.file("odd.mp4"), 65, 64, 50.0), Catch::Contains("even"));
  CHECK_THROWS_AS(render::open_video(scratch.file("zero.gif"), 0, 64, 50.0), std::invalid_argument);
  CHECK_THROWS_AS(render::open_video(scratch.file("rate.gif"), 64, 64, 0.0), std::invalid_argument);
  CHECK(file_count(scratch.path()) == 0);
  // A GIF may have odd sizes.
  auto video = render::open_video(scratch.file("odd.gif"), 65, 33, 50.0);
  render::Image frame;
  frame.resize(65, 33);
  std::fill(frame.pixels.begin(), frame.pixels.end(), 128);
  video->add_frame(frame);
  video->finish();
  CHECK(probe(scratch.file("odd.gif"), scratch) == "65,33,1\n");
}

TEST_CASE("A GIF keeps the colours of its frames") {
  ScratchDir scratch;
  const std::string file = scratch.file("colours.gif");
  const auto images = cartpole_frames(3, 96, 64);
  auto video = render::open_video(file, 96, 64, 50.0);
  for (const auto& image : images) video->add_frame(image);
  video->finish();
  // The last frame, decoded back to RGB.
  const std::string decoded = scratch.file("last.rgb");
  const auto result =
      run_command("ffmpeg -v error -i '" + file + "' -vf 'select=eq(n\\,2)' -frames:v 1 -f rawvideo -pix_fmt rgb24 '" +
                      decoded + "'",
                  scratch);
  REQUIRE(result.exit_code == 0);
  const std::string pixels = safegym::harness_test::read_text(decoded);
  REQUIRE(pixels.size() == images[2].pixels.size());
  double total_error = 0.0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    total_error += std::abs(static_cast<int>(static_cast<unsigned char>(pixels[i])) - images[2].pixels[i]);
  }
  // The colours drawn are in the frame's palette, so they come back exact.
  CHECK(total_error / static_cast<double>(pixels.size()) < 0.1);
}
