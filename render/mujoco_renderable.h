// MujocoRenderable: the Renderable of a MuJoCo env. The env names its cameras and hands over its model and state;
// this class does the rest (camera lookup, the renderer made on the first render, frames per second).
//
// How an env plugs in: derive from it beside Env and implement four functions, optionally a fifth.
//
//   class MyEnv final : public Env, public render::MujocoRenderable {
//    protected:
//     const mjModel& rendered_model() const override { return *simulation_.model(); }
//     mjData& rendered_data() override { return *simulation_.data(); }
//     std::vector<render::NamedCamera> camera_views() const override {
//       return {{"track", render::TrackingCamera{robot_body_, 4.0, 90.0, -45.0}},     // the default
//               {"top", render::FreeCamera{{0.0, 0.0, 0.0}, 8.0, 90.0, -90.0}},
//               {"vision", render::FixedCamera{"vision"}}};                        // a <camera> of the MJCF
//     }
//     int substeps_per_step() const override { return config_.substeps; }
//     void decorate(mjvScene& scene) const override {                               // optional
//       if (robot_in_hazard_) render::set_geom_rgba(scene, hazard_geom_, {1.0F, 0.2F, 0.2F, 1.0F});
//     }
//   };
//
// - rendered_model(): the env's compiled model. It must stay the same model for the env's lifetime (models are
//   compiled once per env instance); the renderer is bound to it.
// - rendered_data(): the env's state, drawn as it is (kinematics as of the last mj_forward, which step and reset
//   leave consistent). Rendering reads it and changes no state.
// - camera_views(): names and descriptions of the cameras; the first is the default; names must be unique.
// - substeps_per_step(): physics steps per env step; frames_per_second() = 1 / (model timestep x substeps).
// - decorate(): change the scene before it is drawn (recolour geoms, add markers); by default nothing.
//
// Then render::render(env, {width, height, camera}) draws it. The renderer (an OSMesa context, a MuJoCo scene and
// GL context) is made on the first render and lives with the env; render from the thread that owns the env.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/mujoco_renderer.h"
#include <safegym/rendering.h>

namespace safegym::render {

struct NamedCamera {
  std::string name;
  CameraView view;
};

class MujocoRenderable : public Renderable {
 public:
  std::vector<std::string> cameras() const final;
  double frames_per_second() const final;

 protected:
  virtual const mjModel& rendered_model() const = 0;
  virtual mjData& rendered_data() = 0;
  virtual std::vector<NamedCamera> camera_views() const = 0;
  virtual int substeps_per_step() const = 0;
  virtual void decorate(mjvScene& scene) const;

  void draw(const std::string& camera, Image& out) final;

  // Draw `view` without decorate() into `out` at width x height: an image observation of the env's own camera.
  // It has a renderer of its own, without multisampling and, unless `shadows`, without shadows (each doubles the
  // frame rate), so render() at another size does not make it rebuild its context; after its first call it does not
  // allocate. Sizes are not checked here; `shadows` must be the same at every call.
  void draw_undecorated(const CameraView& view, int width, int height, Image& out, bool shadows = false);

 private:
  std::unique_ptr<MujocoRenderer> renderer_;
  std::unique_ptr<MujocoRenderer> observation_renderer_;
};

}  // namespace safegym::render
