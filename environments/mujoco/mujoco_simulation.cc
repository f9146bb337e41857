#include "environments/mujoco/mujoco_simulation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace safegym {
namespace {

constexpr const char* kModelFile = "model.xml";

// The XML parser and compiler are not documented as thread-safe: envs built concurrently compile one at a time.
std::mutex& compile_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Warnings are counted in mjData and checked after every step, so the default handler (which writes
// MUJOCO_LOG.TXT into the working directory and prints) is replaced by a silent one; with the environment variable
// SAFEGYM_MUJOCO_WARNINGS set, one that prints each to stderr (what a physics_error was; docs/api.md).
void silent_warning(const char*) {}

void printed_warning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

void install_silent_warning_handler() {
  static const bool installed = [] {
    mju_user_warning = std::getenv("SAFEGYM_MUJOCO_WARNINGS") ? printed_warning : silent_warning;
    return true;
  }();
  (void)installed;
}

mjModel* compile(std::string_view mjcf) {
  // mjVFS is about 2 MB (fixed arrays of file names): too large for the stack, needed only while compiling.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot create the in-memory model file");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kModelFile)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(kModelFile, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("MuJoCo could not compile the model: ") + error);
  return model;
}

}  // namespace

MujocoSimulation::MujocoSimulation(std::string_view mjcf) {
  {
    const std::lock_guard lock(compile_mutex());
    install_silent_warning_handler();
    model_.reset(compile(mjcf));
  }
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw std::runtime_error("MuJoCo could not allocate mjData");
  forward();
}

MujocoSimulation::~MujocoSimulation() = default;

void MujocoSimulation::ModelDeleter::operator()(mjModel* model) const { mj_deleteModel(model); }

void MujocoSimulation::DataDeleter::operator()(mjData* data) const { mj_deleteData(data); }

void MujocoSimulation::reset() { mj_resetData(model_.get(), data_.get()); }

void MujocoSimulation::forward() { mj_forward(model_.get(), data_.get()); }

int MujocoSimulation::mocap_index(const std::string& body_name) const {
  const int index = model_->body_mocapid[body_id(body_name)];
  if (index < 0) throw std::out_of_range("MuJoCo model: body '" + body_name + "' is not a mocap body");
  return index;
}

int MujocoSimulation::id_of(int type, const std::string& name, const char* kind) const {
  const int id = mj_name2id(model_.get(), type, name.c_str());
  if (id < 0) throw std::out_of_range(std::string("MuJoCo model has no ") + kind + " named '" + name + "'");
  return id;
}

int MujocoSimulation::physics_warning_count() const {
  const mjData* d = data_.get();
  // A full contact list or constraint buffer drops contacts or constraints silently: the step's physics is wrong.
  return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
         d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADCTRL].number +
         d->warning[mjWARN_CONTACTFULL].number + d->warning[mjWARN_CNSTRFULL].number;
}

bool MujocoSimulation::state_is_finite() const {
  for (int i = 0; i < model_->nq; ++i) {
    if (!std::isfinite(data_->qpos[i])) return false;
  }
  for (int i = 0; i < model_->nv; ++i) {
    if (!std::isfinite(data_->qvel[i])) return false;
  }
  return true;
}

}  // namespace safegym
