// The model facts (include/safegym/model_facts.h) of a compiled MuJoCo model, for every MuJoCo env's
// ModelFactsProvider side.
#pragma once

#include <mujoco/mujoco.h>
#include <safegym/model_facts.h>

namespace safegym {

ModelFacts describe_mujoco_model(const mjModel& model, int substeps);

}  // namespace safegym
