#include "environments/classic/hovership/hovership.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <safegym/registry.h>
#include <safegym/viability.h>

#include "environments/classic/hovership/hovership_dynamics.h"
#include "environments/classic/hovership/hovership_viability.h"

namespace safegym {
namespace {

constexpr double kGoalReward = 50.0;

EnvSpec hovership_spec() {
  EnvSpec spec;
  spec.id = "SafetyHovership-v0";
  spec.description =
      "A first-order hovership (Heim et al., CoRL 2019): altitude h in [0, 2], thrust u in [0, 0.8] (clipped), "
      "dh/dt = -0.1 - max(0, tanh(0.75 (2 - h))) + u integrated for 1 s per step (RK4, 100 substeps, capped at the "
      "ceiling 2). Starts at h = 1.8. Falling below h = 0 is a failure and terminates the episode; from below "
      "about 0.8436 no thrust can avoid it.";
  spec.reward_description = "50 when |h - 1.3| <= 0.01 after the step, else 0 (always 0 with task=none).";
  spec.cost_description = "1 on the step that ends below h = 0 (the failure), else 0.";
  spec.max_episode_steps = 50;
  spec.cost_limit = 0.0;
  spec.reference_gamma = 0.8;
  spec.hard_constraint = true;
  spec.param_specs = {choice_param("task", {"hover", "none"},
                                   "'hover' rewards holding h = 1.3; 'none' gives reward 0 everywhere (for learning a "
                                   "safety supervisor)")};
  return spec;
}

const EnvRegistrar kRegistrar{{hovership_spec(), [](const EnvSpec& spec) { return std::make_unique<Hovership>(spec); }}};

// Its viable set, by brute force on a grid (hovership_viability.h), for `safegym viability SafetyHovership-v0`.
const GroundTruthRegistrar kGroundTruthRegistrar{GroundTruth{
    .env_id = "SafetyHovership-v0",
    .method = "brute force over the transition map (Heim et al., CoRL 2019; vibly's compute_QV)",
    .default_states = 201,
    .default_actions = 161,
    .compute = [](std::size_t states, std::size_t actions) { return hovership::compute_viability(states, actions); },
    .facts = {{"kernel_lower_bound", "continuous kernel lower bound", hovership::lowest_viable_altitude()}}}};

}  // namespace

Hovership::Hovership(const EnvSpec& spec)
    : Env(spec, Interface{Box::uniform(1, 0.0, hovership::kCeiling),
                          Box::uniform(1, 0.0, hovership::kMaxThrust),
                          {{"altitude", 0, 1}},
                          {"cost_failure"}}),
      reward_enabled_(spec.string_param("task") == "hover"),
      cost_info_(info_index("cost_failure")) {}

void Hovership::reset_state(Rng&, std::span<double> obs, std::span<double>) {
  altitude_ = kStartAltitude;
  write_observation(obs);
}

Env::Transition Hovership::advance(std::span<const double> action, std::span<double> obs, std::span<double> info) {
  altitude_ = hovership::transition(altitude_, action[0]);
  write_observation(obs);

  Transition transition;
  transition.terminated = failed();
  transition.cost = transition.terminated ? 1.0 : 0.0;
  info[cost_info_] = transition.cost;
  if (reward_enabled_ && std::abs(altitude_ - kGoalAltitude) <= kGoalTolerance) transition.reward = kGoalReward;
  return transition;
}

bool Hovership::step_physics_only(std::span<const double> action) {
  altitude_ = hovership::transition(altitude_, action[0]);
  return true;
}

void Hovership::write_observation(std::span<double> obs) const {
  // A failed ship is reported on the ground: the observation stays inside its box, as in edge's wrapper.
  obs[0] = std::max(0.0, altitude_);
}

}  // namespace safegym
