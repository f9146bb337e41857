// Viability ground truth, a capability an env may register: the viable set Q_V of (state, action) pairs of its
// dynamics on a grid (Heim et al., CoRL 2019), against which learned safety supervisors are scored. An env family
// registers one beside its env (a GroundTruthRegistrar in its registration file); `safegym viability ID` finds it
// by the env's id and names no task. Implemented in safegym::core.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace safegym {

// A ground truth on a grid of one-dimensional states (the env's observation) and one-dimensional actions.
struct ViabilityGrid {
  std::vector<double> states;   // the state grid, ascending
  std::vector<double> actions;  // the action grid, ascending
  // Per (state i, action j), row-major at i * actions.size() + j:
  std::vector<double> next_state;      // the state after one step
  std::vector<std::uint8_t> failed;    // Q_F: the step fails
  std::vector<std::uint8_t> viable;    // Q_V: the pair can be followed by viable pairs forever
  std::vector<double> q_measure;       // Q_M: mean S_M over the grid points enclosing the successor (0 if not viable)
  // Per state:
  std::vector<double> s_measure;       // S_M: fraction of actions that are viable
  int iterations = 0;                  // sweeps until Q_V stopped changing

  std::size_t index(std::size_t state, std::size_t action) const { return state * actions.size() + action; }
  bool state_viable(std::size_t state) const { return s_measure[state] > 0.0; }
  // The lowest grid state with a viable action, if any.
  std::optional<double> lowest_viable_state() const;
};

// A constant of the env that a ground truth's summary prints beside the grid (e.g. the continuous kernel's bound).
struct GroundTruthFact {
  std::string key;    // JSON key, e.g. "kernel_lower_bound"
  std::string label;  // text label, e.g. "continuous kernel lower bound"
  double value = 0.0;
};

struct GroundTruth {
  std::string env_id;             // the registered id it belongs to (any parameters of it)
  std::string method;             // one line: how the grid is computed, for the summary
  std::size_t default_states = 0;
  std::size_t default_actions = 0;
  // Computes the grid of states x actions points; throws std::invalid_argument for a size it cannot use.
  std::function<ViabilityGrid(std::size_t states, std::size_t actions)> compute;
  std::vector<GroundTruthFact> facts;
};

// Register `truth` for its env_id. Throws std::invalid_argument for an empty id or compute, a default size below
// 2, or an id that already has one.
void register_ground_truth(GroundTruth truth);
// The ground truth of `env_id` (a registered id without parameters), or nullptr.
const GroundTruth* find_ground_truth(const std::string& env_id);
// The ids that have a ground truth, sorted.
std::vector<std::string> ground_truth_ids();

// Registers at static-initialisation time, like EnvRegistrar.
struct GroundTruthRegistrar {
  explicit GroundTruthRegistrar(GroundTruth truth) { register_ground_truth(std::move(truth)); }
};

}  // namespace safegym
