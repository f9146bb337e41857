#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

namespace safegym::render {
namespace {

// The window-system framebuffer OSMesa insists on; nothing is drawn into it (see the header).
constexpr int kFramebufferSize = 16;
constexpr int kDepthBits = 24;
constexpr int kStencilBits = 8;
constexpr int kAccumBits = 0;

}  // namespace

OsmesaContext::OsmesaContext()
    : context_(OSMesaCreateContextExt(OSMESA_RGBA, kDepthBits, kStencilBits, kAccumBits, nullptr)),
      framebuffer_(static_cast<std::size_t>(kFramebufferSize) * kFramebufferSize * 4) {
  if (!context_) throw std::runtime_error("OSMesa could not create an off-screen OpenGL context");
}

OsmesaContext::~OsmesaContext() {
  release();
  OSMesaDestroyContext(context_);
}

void OsmesaContext::make_current() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, framebuffer_.data(), GL_UNSIGNED_BYTE, kFramebufferSize, kFramebufferSize)) {
    throw std::runtime_error("OSMesa could not make its off-screen OpenGL context current");
  }
}

void OsmesaContext::release() {
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

}  // namespace safegym::render
