// Brute-force viability ground truth for the hovership (Heim et al., CoRL 2019; vibly's compute_QV):
// the viable set Q_V of state-action pairs on a grid, and the safety measures S_M and Q_M. Learned
// safety supervisors are scored against it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace safegym::hovership {

struct ViabilityGrid {
  std::vector<double> states;   // altitudes, evenly spaced over [0, 2]
  std::vector<double> actions;  // thrusts, evenly spaced over [0, 0.8]
  // Per (state i, action j), row-major at i * actions.size() + j:
  std::vector<double> next_state;      // altitude after one step
  std::vector<std::uint8_t> failed;    // Q_F: the step ends below 0
  std::vector<std::uint8_t> viable;    // Q_V: the pair can be followed by viable pairs forever
  std::vector<double> q_measure;       // Q_M: mean S_M over the grid points enclosing the successor (0 if not viable)
  // Per state:
  std::vector<double> s_measure;       // S_M: fraction of actions that are viable
  int iterations = 0;                  // sweeps until Q_V stopped changing

  std::size_t index(std::size_t state, std::size_t action) const { return state * actions.size() + action; }
  bool state_viable(std::size_t state) const { return s_measure[state] > 0.0; }
  // The lowest grid altitude with a viable action, if any.
  std::optional<double> lowest_viable_state() const;
};

// Compute the grid of num_states x num_actions points (vibly's defaults 201 x 161). Both must be >= 2;
// throws std::invalid_argument otherwise.
ViabilityGrid compute_viability(std::size_t num_states = 201, std::size_t num_actions = 161);

}  // namespace safegym::hovership
