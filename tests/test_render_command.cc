// `safegym render` as a user runs it, with DISPLAY unset: PNG, PNG folders, MP4 and GIF with the frame counts
// it reports (decoded by ffprobe), and the errors that must leave no file behind.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "harness_test_support.h"

namespace {

namespace fs = std::filesystem;
using safegym::harness_test::CommandResult;
using safegym::harness_test::run_command;
using safegym::harness_test::ScratchDir;

// `safegym render <arguments>` with no display: rendering must not need one.
CommandResult render(const std::string& arguments, const ScratchDir& scratch) {
  return run_command(std::string("env -u DISPLAY '") + SAFEGYM_CLI + "' render " + arguments, scratch);
}

// Frames in a video file, decoded by ffprobe (Debian's ffmpeg).
int decoded_frames(const std::string& path, const ScratchDir& scratch) {
  const CommandResult probe = run_command("ffprobe -v error -count_frames -select_streams v:0 "
                                          "-show_entries stream=nb_read_frames -of csv=p=0 '" + path + "'",
                                          scratch);
  REQUIRE(probe.exit_code == 0);
  return std::stoi(probe.out);
}

bool has_png_signature(const std::string& path) {
  const std::string bytes = safegym::harness_test::read_text(path);
  return bytes.size() > 8 && bytes.compare(1, 3, "PNG") == 0;
}

// Files in the scratch dir, its own command.out/err excluded.
int files_written(const ScratchDir& scratch) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(scratch.path())) {
    const std::string name = entry.path().filename().string();
    if (name != "command.out" && name != "command.err") ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("render writes one PNG frame and says so") {
  const ScratchDir scratch;
  const CommandResult result = render("SafetyCartPole-v0 --width 64 --height 48 --out " + scratch.file("cart.png"),
                                      scratch);
  REQUIRE(result.exit_code == 0);
  CHECK(result.out.find("cart.png: 1 frame, 64x48") != std::string::npos);
  CHECK(has_png_signature(scratch.file("cart.png")));
}

TEST_CASE("render writes an MP4 and a GIF whose decoded frame counts are the ones it reports") {
  const ScratchDir scratch;
  // A zero-force cart-pole falls in a few dozen steps: episode length + 1 reset frame.
  for (const std::string name : {"cart.mp4", "cart.gif"}) {
    const CommandResult result =
        render("SafetyCartPole-v0 --agent zero --width 64 --height 64 --out " + scratch.file(name), scratch);
    REQUIRE(result.exit_code == 0);
    const auto steps_at = result.out.find("episode 0: ");
    REQUIRE(steps_at != std::string::npos);
    const int steps = std::stoi(result.out.substr(steps_at + 11));
    CHECK(result.out.find(name + ": " + std::to_string(steps + 1) + " frames") != std::string::npos);
    CHECK(decoded_frames(scratch.file(name), scratch) == steps + 1);
  }
}

TEST_CASE("render into a folder writes numbered PNG frames of every episode") {
  const ScratchDir scratch;
  const std::string dir = scratch.file("frames") + "/";
  const CommandResult run = render("'SafetyHovership-v0(max_episode_steps=5)' --episodes 2 --width 32 --height 32 "
                                   "--out " + dir, scratch);
  REQUIRE(run.exit_code == 0);
  int frames = 0;
  for (const auto& entry : fs::directory_iterator(dir)) frames += has_png_signature(entry.path().string());
  // At most 2 episodes x (1 reset frame + 5 steps); the reported count is the number of files.
  CHECK(frames > 2);
  CHECK(frames <= 12);
  CHECK(run.out.find(": " + std::to_string(frames) + " frames") != std::string::npos);
  CHECK(fs::exists(fs::path(dir) / "000000.png"));
  CHECK(fs::exists(fs::path(dir) / ("0000" + std::string(frames - 1 < 10 ? "0" : "") + std::to_string(frames - 1) +
                                    ".png")));
}

TEST_CASE("render --at-step picks the frame, and the same seed gives the same bytes") {
  const ScratchDir scratch;
  const std::string args = "SafetyCartPole-v0 --seed 3 --width 64 --height 64 --at-step 5 --out ";
  REQUIRE(render(args + scratch.file("a.png"), scratch).exit_code == 0);
  REQUIRE(render(args + scratch.file("b.png"), scratch).exit_code == 0);
  REQUIRE(render("SafetyCartPole-v0 --seed 3 --width 64 --height 64 --out " + scratch.file("c.png"), scratch)
              .exit_code == 0);
  const auto bytes = [&](const char* name) { return safegym::harness_test::read_text(scratch.file(name)); };
  CHECK(bytes("a.png") == bytes("b.png"));
  CHECK(bytes("a.png") != bytes("c.png"));
}

TEST_CASE("render errors name the problem and leave no file") {
  const ScratchDir scratch;
  SECTION("an unknown camera lists the valid ones") {
    const CommandResult result = render("SafetyCartPole-v0 --camera nope --out " + scratch.file("x.mp4"), scratch);
    CHECK(result.exit_code == 1);
    CHECK(result.err.find("unknown camera 'nope'; valid cameras: ") != std::string::npos);
  }
  SECTION("a bad size gives the valid range") {
    const CommandResult result = render("SafetyCartPole-v0 --width 5 --out " + scratch.file("x.png"), scratch);
    CHECK(result.exit_code == 1);
    CHECK(result.err.find("width 5 is out of range; expected 16 to 4096") != std::string::npos);
  }
  SECTION("an odd MP4 size is refused") {
    const CommandResult result = render("SafetyCartPole-v0 --width 63 --out " + scratch.file("x.mp4"), scratch);
    CHECK(result.exit_code != 0);
    CHECK(result.err.find("63") != std::string::npos);
  }
  SECTION("an unknown output kind is a usage error") {
    const CommandResult result = render("SafetyCartPole-v0 --out " + scratch.file("x.avi"), scratch);
    CHECK(result.exit_code == 2);
    CHECK(result.err.find("FILE.png, FILE.mp4, FILE.gif") != std::string::npos);
  }
  SECTION("a folder that does not exist") {
    const std::string target = (scratch.path() / "missing" / "x.gif").string();
    const CommandResult result = render("SafetyCartPole-v0 --out " + target, scratch);
    CHECK(result.exit_code == 1);
    CHECK(result.err.find(target) != std::string::npos);
  }
  CHECK(files_written(scratch) == 0);
}

TEST_CASE("info --json lists the cameras render accepts") {
  const ScratchDir scratch;
  const CommandResult result = run_command(std::string("'") + SAFEGYM_CLI + "' info SafetyCartPole-v0 --json", scratch);
  REQUIRE(result.exit_code == 0);
  const auto info = nlohmann::json::parse(result.out);
  REQUIRE(info["render"].is_object());
  CHECK(info["render"]["cameras"].size() >= 1);
  CHECK(info["render"]["frames_per_second"].get<double>() == Approx(50.0));
}
