// MujocoSimulation: one compiled MuJoCo model and its data, owned together.
//
// The model is compiled once, from an MJCF string, when the simulation is built; episodes reset the data and
// move bodies, never recompile. MuJoCo warnings are silenced (its default handler writes MUJOCO_LOG.TXT into
// the working directory) and reported per step instead: step() returns false when the physics failed.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

namespace safegym {

class MujocoSimulation {
 public:
  // Compile `mjcf` (a complete MJCF document). Throws std::runtime_error with MuJoCo's message on failure.
  explicit MujocoSimulation(std::string_view mjcf);
  ~MujocoSimulation();
  MujocoSimulation(const MujocoSimulation&) = delete;
  MujocoSimulation& operator=(const MujocoSimulation&) = delete;

  const mjModel* model() const { return model_.get(); }
  mjModel* model() { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* data() { return data_.get(); }

  // mj_resetData: the state of the model's keyframe-free defaults (qpos0, zero velocities, time 0).
  void reset();
  // mj_forward: positions, contacts and sensors consistent with the current state.
  void forward();
  // `substeps` x mj_step, then mj_forward so sensors match the final state. Returns false if MuJoCo reported a
  // bad number (qpos, qvel, qacc, ctrl), a full contact list or constraint buffer (contacts or constraints were
  // dropped), or the state became non-finite during these substeps.
  template <typename BeforeSubstep>
  bool step(int substeps, BeforeSubstep&& before_substep) {
    const int warnings_before = physics_warning_count();
    for (int i = 0; i < substeps; ++i) {
      before_substep();
      mj_step(model_.get(), data_.get());
    }
    mj_forward(model_.get(), data_.get());
    return physics_warning_count() == warnings_before && state_is_finite();
  }
  bool step(int substeps) {
    return step(substeps, [] {});
  }
  // Gymnasium's MujocoEnv step: `substeps` x mj_step, then mj_rnePostConstraint (cacc, cfrc_int, cfrc_ext) and no
  // mj_forward, so the position-derived arrays (xpos, xipos, cinert, cvel, qfrc_actuator) stay those of the last
  // internal evaluation, one integration behind qpos, as the references read them. Returns false as step() does.
  bool step_lagged(int substeps) {
    const int warnings_before = physics_warning_count();
    for (int i = 0; i < substeps; ++i) mj_step(model_.get(), data_.get());
    mj_rnePostConstraint(model_.get(), data_.get());
    return physics_warning_count() == warnings_before && state_is_finite();
  }

  // Ids by name; throw std::out_of_range naming the missing name.
  int body_id(const std::string& name) const { return id_of(mjOBJ_BODY, name, "body"); }
  int geom_id(const std::string& name) const { return id_of(mjOBJ_GEOM, name, "geom"); }
  int joint_id(const std::string& name) const { return id_of(mjOBJ_JOINT, name, "joint"); }
  int sensor_id(const std::string& name) const { return id_of(mjOBJ_SENSOR, name, "sensor"); }
  int site_id(const std::string& name) const { return id_of(mjOBJ_SITE, name, "site"); }
  // The index into mocap_pos / mocap_quat of a mocap body.
  int mocap_index(const std::string& body_name) const;

 private:
  // Defined in the .cc, so code including this header needs no MuJoCo symbols unless it steps the simulation.
  struct ModelDeleter {
    void operator()(mjModel* model) const;
  };
  struct DataDeleter {
    void operator()(mjData* data) const;
  };

  int id_of(int type, const std::string& name, const char* kind) const;
  int physics_warning_count() const;
  bool state_is_finite() const;

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
};

}  // namespace safegym
