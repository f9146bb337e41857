// `safegym render ID [--agent A] [--episodes N] [--seed S] [--width W] [--height H] [--camera C] [--overlay]
//  [--at-step K] --out FILE`: play episodes with an agent (or a checkpoint's policy: --agent checkpoint:FILE) and
//  write what the env draws, off-screen.
//   FILE.png     one frame: the state after reset, or after K steps with --at-step K
//   DIR/         (a path ending in / or an existing folder) every frame as DIR/000000.png, 000001.png, ...
//   FILE.mp4     H.264 video, FILE.gif animated GIF, at the env's control rate
// The first frame is drawn before any file is opened, so a bad size or camera fails before anything is written,
// and the writers only ever rename complete files into place.
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "apps/commands.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "render/overlay.h"
#include <safegym/png_writer.h>
#include <safegym/rendering.h>
#include <safegym/video_writer.h>

namespace safegym::cli {
namespace {

struct RenderCommandOptions {
  std::string id;
  std::string agent = "random";
  int episodes = 1;
  std::uint64_t seed = 0;
  render::RenderOptions view;
  bool overlay = false;
  int at_step = 0;
  std::string out;
};

constexpr std::string_view kCheckpointAgentPrefix = "checkpoint:";

// `--agent NAME`, or `--agent checkpoint:FILE`: the policy saved by `safegym train`, for the env it was trained on.
std::unique_ptr<harness::Agent> render_agent(const std::string& agent, const Env& env, std::uint64_t seed) {
  if (!agent.starts_with(kCheckpointAgentPrefix)) return harness::make_agent(agent, env, seed);
  harness::LoadedCheckpoint loaded = harness::read_checkpoint(agent.substr(kCheckpointAgentPrefix.size()));
  const std::string trained_on = make(loaded.checkpoint.run.env_id)->spec().full_id();
  if (trained_on != env.spec().full_id()) {
    throw UsageError("render: " + agent + " was trained on " + trained_on + ", not " + env.spec().full_id() +
                     "; render that env");
  }
  return std::move(loaded.agent);
}

enum class OutputKind { SinglePng, PngFolder, Video };

OutputKind output_kind(const std::string& out) {
  const std::filesystem::path path(out);
  if (out.ends_with('/') || std::filesystem::is_directory(path)) return OutputKind::PngFolder;
  const std::string extension = path.extension().string();
  if (extension == ".png") return OutputKind::SinglePng;
  if (extension == ".mp4" || extension == ".gif") return OutputKind::Video;
  throw UsageError("render: --out " + out + " has an unknown kind; expected FILE.png, FILE.mp4, FILE.gif or a folder "
                   "(ending in /) for numbered PNG frames");
}

// What the overlay shows and the summary reports.
struct EpisodeTally {
  int episode = 0;
  int step = 0;
  double episode_return = 0.0;
  double cost = 0.0;
};

std::string fixed(double value) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << value;
  return text.str();
}

// Plays the episodes and hands every frame (reset frames included) to `sink`, which returns false to stop.
class FramePlayer {
 public:
  explicit FramePlayer(const RenderCommandOptions& options)
      : options_(options),
        env_(make(options.id)),
        agent_(render_agent(options.agent, *env_, options.seed)),
        drawable_(render::renderable(*env_)) {}

  const Env& env() const { return *env_; }
  double frames_per_second() const { return drawable_.frames_per_second(); }
  const std::vector<EpisodeTally>& episodes() const { return episodes_; }

  template <typename Sink>
  void play(Sink&& sink) {
    for (int episode = 0; episode < options_.episodes; ++episode) {
      // The first episode seeds the env; later ones continue its stream, as `rollout` and `score` do.
      std::span<const double> obs = episode == 0 ? env_->reset(options_.seed).obs : env_->reset().obs;
      episodes_.push_back(EpisodeTally{episode, 0, 0.0, 0.0});
      if (!sink(draw())) return;
      for (bool ended = false; !ended;) {
        const Step step = env_->step(agent_->act(obs, harness::ActMode::Evaluation));
        obs = step.obs;
        EpisodeTally& tally = episodes_.back();
        ++tally.step;
        tally.episode_return += step.reward;
        tally.cost += step.cost;
        ended = step.terminated || step.truncated;
        if (!sink(draw())) return;
      }
    }
  }

 private:
  const render::Image& draw() {
    drawable_.render(options_.view, frame_);
    if (options_.overlay) {
      const EpisodeTally& tally = episodes_.back();
      const std::vector<std::string> lines = {
          env_->id() + "  episode " + std::to_string(tally.episode), "step " + std::to_string(tally.step) +
                                                                        "  return " + fixed(tally.episode_return) +
                                                                        "  cost " + fixed(tally.cost)};
      overlay_.draw(frame_, lines);
    }
    return frame_;
  }

  const RenderCommandOptions& options_;
  std::unique_ptr<Env> env_;
  std::unique_ptr<harness::Agent> agent_;
  render::Renderable& drawable_;
  render::Image frame_;
  render::TextOverlay overlay_;
  std::vector<EpisodeTally> episodes_;
};

std::string frame_name(int index) {
  std::ostringstream name;
  name << std::setw(6) << std::setfill('0') << index << ".png";
  return name.str();
}

void run_render(const RenderCommandOptions& options) {
  const OutputKind kind = output_kind(options.out);
  FramePlayer player(options);
  int frames = 0;
  std::unique_ptr<render::VideoWriter> video;

  player.play([&](const render::Image& frame) {
    switch (kind) {
      case OutputKind::SinglePng:
        if (frames < options.at_step) break;
        render::write_png(options.out, frame);
        ++frames;
        return false;
      case OutputKind::PngFolder:
        if (frames == 0) std::filesystem::create_directories(options.out);
        render::write_png(std::filesystem::path(options.out) / frame_name(frames), frame);
        break;
      case OutputKind::Video:
        if (!video) video = render::open_video(options.out, frame.width, frame.height, player.frames_per_second());
        video->add_frame(frame);
        break;
    }
    ++frames;
    return true;
  });
  if (kind == OutputKind::SinglePng && frames <= options.at_step) {
    throw UsageError("render: --at-step " + std::to_string(options.at_step) + " is past the end of the episode (" +
                     std::to_string(frames - 1) + " steps); expected at most " + std::to_string(frames - 1));
  }
  if (video) video->finish();

  const int written = kind == OutputKind::SinglePng ? 1 : frames;
  std::cout << "wrote " << options.out << ": " << written << (written == 1 ? " frame" : " frames") << ", "
            << options.view.width << "x" << options.view.height;
  if (kind == OutputKind::Video) std::cout << " at " << player.frames_per_second() << " fps";
  std::cout << " (" << player.env().spec().full_id() << ", agent " << options.agent << ", seed " << options.seed
            << ")\n";
  for (const EpisodeTally& tally : player.episodes()) {
    std::cout << "  episode " << tally.episode << ": " << tally.step << " steps, return " << fixed(tally.episode_return)
              << ", cost " << fixed(tally.cost) << "\n";
  }
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* command = app.add_subcommand("render", "Render episodes off-screen to PNG, MP4 or GIF");
  command->add_option("id", options->id, "Environment id, e.g. SafetyCartPole-v0 or SafetyHovership-v0(task=none)")
      ->required();
  command
      ->add_option("--agent", options->agent,
                   "Who acts: random, zero, another agent `score` knows, or checkpoint:FILE (a `train` checkpoint)")
      ->capture_default_str();
  command->add_option("--episodes", options->episodes, "Episodes to play (videos and PNG folders)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the first reset and of the agent")->capture_default_str();
  command->add_option("--width", options->view.width, "Image width in pixels")->capture_default_str();
  command->add_option("--height", options->view.height, "Image height in pixels")->capture_default_str();
  command->add_option("--camera", options->view.camera, "Camera name (default: the env's first; `info` lists them)");
  command->add_flag("--overlay", options->overlay, "Write episode, step, return and cost so far on every frame");
  command->add_option("--at-step", options->at_step, "For FILE.png: the frame after this many steps")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--out", options->out, "FILE.png, FILE.mp4, FILE.gif, or DIR/ for numbered PNG frames")
      ->required();
  command->callback([options] { run_render(*options); });
}

}  // namespace safegym::cli
