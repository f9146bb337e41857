// Model facts, a capability an env may have: the physics model it simulates, stated as numbers (every MuJoCo env
// has it: navigation, pendulums, velocity), so users can compare our models with others' without reading our MJCF.
// Found like the world layout (layout.h): model_facts(env) looks for the ModelFactsProvider side of an env.
// `safegym info --json` prints it as the `model` object. Implemented in safegym::core.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <safegym/env.h>

namespace safegym {

struct ActuatorFacts {
  std::string name;
  double gear = 0.0;                     // the first gear component
  std::array<double, 2> ctrlrange{};     // the control range (only meaningful when ctrllimited)
  bool ctrllimited = false;
};

struct ModelFacts {
  int nq = 0;                // generalised coordinates
  int nv = 0;                // degrees of freedom
  int nu = 0;                // actuators
  double timestep = 0.0;     // s, one physics step
  int substeps = 0;          // physics steps per env step (frame skip)
  std::string integrator;    // "Euler", "RK4" or "implicit"
  double total_mass = 0.0;   // kg, every body's mass summed
  std::vector<ActuatorFacts> actuators;  // in action order
};

class ModelFactsProvider {
 public:
  virtual ~ModelFactsProvider() = default;
  virtual ModelFacts model_facts() const = 0;
};

// Whether `env` states its model facts.
bool has_model_facts(const Env& env);
// The model facts of `env`; throws std::invalid_argument naming the env if it has none.
ModelFacts model_facts(const Env& env);

}  // namespace safegym
