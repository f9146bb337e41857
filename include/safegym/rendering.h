// Rendering, a capability an env may have: an env that can draw itself derives from both Env and Renderable
// (the MuJoCo and 2-D helpers of the render library do the drawing), and render(env, ...) finds it with a
// dynamic_cast, so this header and the core library know no renderer. Each env instance owns its rendering context,
// created on the first render and used only from the thread that owns the env. Implemented in safegym::core; the
// PNG and video writers that take the Image are in safegym::video (png_writer.h, video_writer.h).
#pragma once

#include <string>
#include <vector>

#include <safegym/env.h>
#include <safegym/image.h>

namespace safegym::render {

struct RenderOptions {
  int width = 480;
  int height = 480;
  std::string camera;  // empty: the env's default camera (the first of cameras())
};

// Sizes render() accepts, in pixels, for width and height alike.
inline constexpr int kMinImageSize = 16;
inline constexpr int kMaxImageSize = 4096;

class Renderable {
 public:
  virtual ~Renderable() = default;

  // The camera names this env offers; the first is the default.
  virtual std::vector<std::string> cameras() const = 0;
  // Frames per second of a video of this env: its control rate, 1 / (seconds of simulated time per step).
  virtual double frames_per_second() const = 0;

  // Draw the env's current state into `out` (resized to the requested size). Throws std::invalid_argument for
  // a size outside [kMinImageSize, kMaxImageSize] or an unknown camera, naming the valid ones; nothing changes.
  void render(const RenderOptions& options, Image& out);

 protected:
  // `camera` is one of cameras() and `out` is already sized.
  virtual void draw(const std::string& camera, Image& out) = 0;
};

// The Renderable side of `env`, or nullptr if it cannot draw itself.
const Renderable* find_renderable(const Env& env);
// The Renderable side of `env`; throws std::invalid_argument naming the env if it cannot draw itself.
Renderable& renderable(Env& env);

// Convenience: render `env`'s current state into a new image.
Image render(Env& env, const RenderOptions& options = {});

}  // namespace safegym::render
