#include "render/mujoco_renderable.h"

#include <algorithm>

namespace safegym::render {

std::vector<std::string> MujocoRenderable::cameras() const {
  std::vector<std::string> names;
  for (const NamedCamera& camera : camera_views()) names.push_back(camera.name);
  return names;
}

double MujocoRenderable::frames_per_second() const {
  return 1.0 / (rendered_model().opt.timestep * substeps_per_step());
}

void MujocoRenderable::decorate(mjvScene&) const {}

void MujocoRenderable::draw(const std::string& camera, Image& out) {
  const std::vector<NamedCamera> views = camera_views();
  // Renderable::render has checked that `camera` is one of them.
  const auto chosen =
      std::find_if(views.begin(), views.end(), [&](const NamedCamera& view) { return view.name == camera; });
  if (!renderer_) renderer_ = std::make_unique<MujocoRenderer>(rendered_model());
  renderer_->render(rendered_data(), chosen->view, out.width, out.height, out,
                    [this](mjvScene& scene) { decorate(scene); });
}

void MujocoRenderable::draw_undecorated(const CameraView& view, int width, int height, Image& out, bool shadows) {
  if (!observation_renderer_) {
    observation_renderer_ =
        std::make_unique<MujocoRenderer>(rendered_model(), RenderStyle{.multisampling = false, .shadows = shadows});
  }
  observation_renderer_->render(rendered_data(), view, width, height, out);
}

}  // namespace safegym::render
