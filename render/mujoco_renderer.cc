#include "render/mujoco_renderer.h"

#include <dlfcn.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>

#include <safegym/rendering.h>

namespace safegym::render {
namespace {

// Room in the scene for geoms a task adds in its decorator, beyond the model's geoms and sites.
constexpr int kDecorationGeoms = 500;

// Shadow map side per pixel of the image's larger side. In software rendering the shadow map dominates the frame
// time (MuJoCo's default is 4096 x 4096: 25 frames/s at 64 x 64); a finer map than this shows little more.
constexpr int kShadowMapSidePerImagePixel = 4;

// How MuJoCo 2.2.2 finds its GL functions (found by experiment with LD_DEBUG=symbols,files; no environment
// variable is involved, MUJOCO_GL is not read by 2.2.2): every mjr_makeContext runs its glad loader, which looks up
// eglGetProcAddress, then OSMesaGetProcAddress, then glXGetProcAddressARB with dlsym(RTLD_DEFAULT) and loads every
// GL function through the first one found; when none is visible it tries an already loaded libGLX, libGL, libEGL,
// libOSMesa. libsafegym links libOSMesa, so OSMesa's is found: also when libsafegym is dlopened with RTLD_LOCAL
// (Python), as the lookup then covers libmujoco's own load group, and also with a libGL in the process, as GLX comes
// after OSMesa. Only a loaded libEGL wins over it: glad then takes EGL, which has no current context, fails and
// MuJoCo ends the process ("gladLoadGL error"). That case is refused with an exception instead.
void check_mujoco_will_load_osmesa() {
  if (dlsym(RTLD_DEFAULT, "eglGetProcAddress") != nullptr) {
    throw std::runtime_error(
        "MuJoCo renderer: libEGL is loaded in this process, so MuJoCo's GL loader would take EGL's functions instead "
        "of OSMesa's and fail; render in a process that does not load libEGL");
  }
}

// The glad loader writes process-wide function pointers on every mjr_makeContext: contexts of envs on different
// threads are made and freed one at a time.
std::mutex& gl_loader_mutex() {
  static std::mutex mutex;
  return mutex;
}

void check_size(const char* what, int value) {
  if (value < 1 || value > kMaxImageSize) {
    throw std::invalid_argument(std::string("MuJoCo renderer: image ") + what + " " + std::to_string(value) +
                                " is out of range; expected 1 to " + std::to_string(kMaxImageSize) + " pixels");
  }
}

std::string camera_names(const mjModel& model) {
  if (model.ncam == 0) return "it has none";
  std::string names = "its cameras: ";
  for (int i = 0; i < model.ncam; ++i) names += (i == 0 ? "" : ", ") + std::string(model.names + model.name_camadr[i]);
  return names;
}

void set_orbit(mjvCamera& camera, double distance, double azimuth, double elevation) {
  camera.distance = distance;
  camera.azimuth = azimuth;
  camera.elevation = elevation;
}

// The mjvCamera of a description, built afresh for every render so that an image depends on the state alone.
mjvCamera mjv_camera_of(const mjModel& model, const mjData& data, const CameraView& view) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  if (const auto* free = std::get_if<FreeCamera>(&view)) {
    camera.type = mjCAMERA_FREE;
    std::copy(free->lookat.begin(), free->lookat.end(), camera.lookat);
    set_orbit(camera, free->distance, free->azimuth, free->elevation);
  } else if (const auto* tracking = std::get_if<TrackingCamera>(&view)) {
    if (tracking->body < 0 || tracking->body >= model.nbody) {
      throw std::invalid_argument("MuJoCo renderer: tracking camera body id " + std::to_string(tracking->body) +
                                  " is out of range; expected 0 to " + std::to_string(model.nbody - 1));
    }
    // Not mjCAMERA_TRACKING: that one moves its lookat towards the body through a time-based filter kept in the
    // mjvCamera, so its image would depend on earlier renders. A free camera aimed at the body's subtree centre of
    // mass follows it exactly.
    camera.type = mjCAMERA_FREE;
    const mjtNum* centre_of_mass = data.subtree_com + 3 * tracking->body;
    std::copy(centre_of_mass, centre_of_mass + 3, camera.lookat);
    set_orbit(camera, tracking->distance, tracking->azimuth, tracking->elevation);
  } else {
    const std::string& name = std::get<FixedCamera>(view).model_camera;
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = mj_name2id(&model, mjOBJ_CAMERA, name.c_str());
    if (camera.fixedcamid < 0) {
      throw std::invalid_argument("MuJoCo renderer: the model has no camera named '" + name + "'; " +
                                  camera_names(model));
    }
  }
  return camera;
}

// glReadPixels delivers the bottom row first; an Image holds the top row first.
void flip_rows(Image& image) {
  const auto row_bytes = static_cast<std::ptrdiff_t>(image.width) * 3;
  auto top = image.pixels.begin();
  auto bottom = image.pixels.end() - row_bytes;
  for (; top < bottom; top += row_bytes, bottom -= row_bytes) std::swap_ranges(top, top + row_bytes, bottom);
}

}  // namespace

void set_geom_rgba(mjvScene& scene, int geom_id, const std::array<float, 4>& rgba) {
  for (int i = 0; i < scene.ngeom; ++i) {
    mjvGeom& geom = scene.geoms[i];
    if (geom.objtype == mjOBJ_GEOM && geom.objid == geom_id) std::copy(rgba.begin(), rgba.end(), geom.rgba);
  }
}

MujocoRenderer::MujocoRenderer(const mjModel& model, RenderStyle style) : model_(model), style_(style) {
  mjv_defaultOption(&options_);
  mjv_defaultPerturb(&no_perturbation_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(&model_, &scene_, model_.ngeom + model_.nsite + kDecorationGeoms);
  scene_.flags[mjRND_SHADOW] = style_.shadows ? 1 : 0;
  mjr_defaultContext(&context_);
}

MujocoRenderer::~MujocoRenderer() {
  if (has_context_) {
    // If the context cannot be made current, mjr_freeContext cannot run; destroying gl_ frees the GL objects anyway.
    try {
      const OsmesaContext::Current current(gl_);
      const std::lock_guard lock(gl_loader_mutex());
      mjr_freeContext(&context_);
    } catch (const std::runtime_error&) {
    }
  }
  mjv_freeScene(&scene_);
}

void MujocoRenderer::render(mjData& data, const CameraView& camera, int width, int height, Image& out,
                            const SceneDecorator& decorate) {
  check_size("width", width);
  check_size("height", height);
  mjvCamera mjv_camera = mjv_camera_of(model_, data, camera);
  const OsmesaContext::Current current(gl_);
  prepare_gl(width, height);

  mjv_updateScene(&model_, &data, &options_, &no_perturbation_, &mjv_camera, mjCAT_ALL, &scene_);
  if (decorate) decorate(scene_);
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &scene_, &context_);
  out.resize(width, height);
  mjr_readPixels(out.pixels.data(), nullptr, viewport, &context_);
  flip_rows(out);
}

void MujocoRenderer::prepare_gl(int width, int height) {
  if (has_context_ && context_.offWidth == width && context_.offHeight == height) return;

  // mjr_makeContext sizes the offscreen framebuffer and the shadow map from the model's vis.global.offwidth/offheight
  // and vis.quality.shadowsize. The model is the env's, shared with its physics, and is not changed behind its back:
  // the context is made from a shallow copy of the mjModel struct (sharing its arrays, which mjr_makeContext only
  // reads) that carries the image size and a shadow map scaled to it. A new size makes a new context, re-uploading
  // meshes and textures: sizes rarely change (one per rollout), and a framebuffer of exactly the image size keeps
  // images of a state identical whatever was rendered before.
  mjModel sized_model = model_;
  sized_model.vis.global.offwidth = width;
  sized_model.vis.global.offheight = height;
  if (!style_.multisampling) sized_model.vis.quality.offsamples = 0;
  sized_model.vis.quality.shadowsize =
      std::min(model_.vis.quality.shadowsize, kShadowMapSidePerImagePixel * std::max(width, height));

  const std::lock_guard lock(gl_loader_mutex());
  if (has_context_) {
    mjr_freeContext(&context_);
    has_context_ = false;
  }
  check_mujoco_will_load_osmesa();
  // Text is drawn by the 2-D overlay, not by MuJoCo: the smallest font keeps the context cheap to make.
  mjr_makeContext(&sized_model, &context_, mjFONTSCALE_50);
  has_context_ = true;
  // mjr_render draws into, and mjr_readPixels reads from, the offscreen framebuffer, never OSMesa's own buffer.
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
}

}  // namespace safegym::render
