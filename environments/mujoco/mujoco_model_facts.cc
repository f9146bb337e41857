#include "environments/mujoco/mujoco_model_facts.h"

namespace safegym {
namespace {

const char* integrator_name(int integrator) {
  switch (integrator) {
    case mjINT_EULER: return "Euler";
    case mjINT_RK4: return "RK4";
    default: return "implicit";
  }
}

}  // namespace

ModelFacts describe_mujoco_model(const mjModel& model, int substeps) {
  ModelFacts facts;
  facts.nq = model.nq;
  facts.nv = model.nv;
  facts.nu = model.nu;
  facts.timestep = model.opt.timestep;
  facts.substeps = substeps;
  facts.integrator = integrator_name(model.opt.integrator);
  for (int body = 0; body < model.nbody; ++body) facts.total_mass += model.body_mass[body];
  for (int u = 0; u < model.nu; ++u) {
    const char* name = mj_id2name(&model, mjOBJ_ACTUATOR, u);
    facts.actuators.push_back({name ? name : "", model.actuator_gear[6 * u],
                               {model.actuator_ctrlrange[2 * u], model.actuator_ctrlrange[2 * u + 1]},
                               model.actuator_ctrllimited[u] != 0});
  }
  return facts;
}

}  // namespace safegym
