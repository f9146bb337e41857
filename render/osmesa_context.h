// OsmesaContext: an off-screen OpenGL context rendered in software by Mesa (OSMesa), so drawing needs neither a
// display (DISPLAY may be unset) nor a GPU. One per renderer instance; use it from one thread at a time. The renderer
// makes it current for each frame and releases it after (Current does both): a context left current on a thread
// (the calling thread of a VectorEnv steps envs too) outlives its env there, and the next context made current on that
// thread crashed (tests/test_navigation_vision.cc); an env of an asynchronous VectorEnv is also drawn by whichever
// worker claims it.
//
// OSMesa draws into a framebuffer in our own memory. That buffer is only what OSMesaMakeCurrent requires: the
// MuJoCo renderer draws into MuJoCo's offscreen framebuffer object and reads it back from there. How MuJoCo finds
// OSMesa's GL functions is explained in mujoco_renderer.cc.
#pragma once

#include <cstdint>
#include <vector>

struct osmesa_context;  // OSMesaContext of <GL/osmesa.h>, kept out of this header

namespace safegym::render {

class OsmesaContext {
 public:
  // Throws std::runtime_error if Mesa cannot create the context.
  OsmesaContext();
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Make this the calling thread's current GL context (a no-op if it already is). Throws std::runtime_error on
  // failure.
  void make_current();
  // Leave the calling thread without this context, if it has it.
  void release();

  // Current on the calling thread for the scope's lifetime.
  class Current {
   public:
    explicit Current(OsmesaContext& context) : context_(context) { context_.make_current(); }
    ~Current() { context_.release(); }
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;

   private:
    OsmesaContext& context_;
  };

 private:
  osmesa_context* context_ = nullptr;
  std::vector<std::uint8_t> framebuffer_;
};

}  // namespace safegym::render
