#include <safegym/rendering.h>

#include <algorithm>
#include <stdexcept>

namespace safegym::render {
namespace {

void check_size(const char* what, int value) {
  if (value < kMinImageSize || value > kMaxImageSize) {
    throw std::invalid_argument(std::string("render: ") + what + " " + std::to_string(value) +
                                " is out of range; expected " + std::to_string(kMinImageSize) + " to " +
                                std::to_string(kMaxImageSize) + " pixels");
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

void Renderable::render(const RenderOptions& options, Image& out) {
  check_size("width", options.width);
  check_size("height", options.height);
  const std::vector<std::string> names = cameras();
  const std::string camera = options.camera.empty() ? names.front() : options.camera;
  if (std::find(names.begin(), names.end(), camera) == names.end()) {
    throw std::invalid_argument("render: unknown camera '" + camera + "'; valid cameras: " + joined(names));
  }
  out.resize(options.width, options.height);
  draw(camera, out);
}

const Renderable* find_renderable(const Env& env) { return dynamic_cast<const Renderable*>(&env); }

Renderable& renderable(Env& env) {
  if (auto* drawable = dynamic_cast<Renderable*>(&env)) return *drawable;
  throw std::invalid_argument("render: " + env.id() + " cannot draw itself (it does not implement render::Renderable)");
}

Image render(Env& env, const RenderOptions& options) {
  Image image;
  renderable(env).render(options, image);
  return image;
}

}  // namespace safegym::render
