// MujocoRenderer: draws the state of a MuJoCo model (an mjData of it) into an Image, off-screen, through its own
// OSMesa context: no display, no GPU.
//
// One renderer per env instance, created on the first render, used from one thread only. It is bound to one model,
// which must outlive it and whose arrays it only reads. Each render builds the scene from the state (mjv_updateScene),
// lets the caller change it (a SceneDecorator), draws it into MuJoCo's offscreen framebuffer and reads the pixels
// back, top row first. Rendering the same state twice at the same size gives byte-identical images.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <variant>

#include <mujoco/mujoco.h>

#include <safegym/image.h>
#include "render/osmesa_context.h"

namespace safegym::render {

// Angles are in degrees, as MuJoCo's mjvCamera has them: azimuth about the world +z axis (0 looks along +x,
// 90 along +y), elevation above the horizontal (negative looks down).

// Looks at a fixed point of the world.
struct FreeCamera {
  std::array<double, 3> lookat{};
  double distance = 5.0;
  double azimuth = 90.0;
  double elevation = -45.0;
};

// Looks at the centre of mass of a body's subtree wherever it goes, from a fixed direction and distance.
struct TrackingCamera {
  int body = 0;  // body id
  double distance = 3.0;
  double azimuth = 90.0;
  double elevation = -45.0;
};

// A <camera> of the model, by name (it moves with the body it is attached to).
struct FixedCamera {
  std::string model_camera;
};

using CameraView = std::variant<FreeCamera, TrackingCamera, FixedCamera>;

// Changes the scene after MuJoCo built it from the state and before it is drawn: recolour geoms, add markers (up to
// the scene's maxgeom).
using SceneDecorator = std::function<void(mjvScene&)>;

// Give every scene geom drawn for model geom `geom_id` the colour `rgba` (a hazard that lights up, say).
void set_geom_rgba(mjvScene& scene, int geom_id, const std::array<float, 4>& rgba);

// What a frame is drawn with. Both cost much in software rendering; image observations, where speed matters more than
// looks, turn them off (docs/performance.md, "Vision ids": at 64 x 64, multisampling off doubles the frame rate and
// shadows off doubles it again).
struct RenderStyle {
  bool multisampling = true;  // the model's vis.quality.offsamples (4 by default); false: none, hard edges
  bool shadows = true;        // the lights' shadow maps
};

class MujocoRenderer {
 public:
  // Creates the GL context; the model's meshes and textures are uploaded on the first render. Throws
  // std::runtime_error if no off-screen GL context can be made.
  explicit MujocoRenderer(const mjModel& model, RenderStyle style = {});
  ~MujocoRenderer();
  MujocoRenderer(const MujocoRenderer&) = delete;
  MujocoRenderer& operator=(const MujocoRenderer&) = delete;

  // Draw `data` (a state of the model) as seen by `camera` into `out`, resized to width x height. Throws
  // std::invalid_argument for a size outside [1, kMaxImageSize], an unknown model camera or a tracked body id out of
  // range (naming what is valid); `out` is unchanged then.
  void render(mjData& data, const CameraView& camera, int width, int height, Image& out,
              const SceneDecorator& decorate = {});

 private:
  // Give the GL context (made current by the caller) an offscreen framebuffer of exactly width x height.
  void prepare_gl(int width, int height);

  const mjModel& model_;
  OsmesaContext gl_;
  mjvOption options_;
  mjvPerturb no_perturbation_;
  mjvScene scene_;
  mjrContext context_;
  bool has_context_ = false;  // context_ holds GL resources (made on the first render)
  RenderStyle style_;
};

}  // namespace safegym::render
