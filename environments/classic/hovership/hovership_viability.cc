#include "environments/classic/hovership/hovership_viability.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "environments/classic/hovership/hovership_dynamics.h"

namespace safegym::hovership {
namespace {

std::vector<double> linspace(double low, double high, std::size_t n) {
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = low + (high - low) * static_cast<double>(i) / static_cast<double>(n - 1);
  return values;
}

// The grid points that enclose a successor state, as vibly encodes it: the point itself when the
// successor lies exactly on the grid, else the in-range neighbours of its np.digitize bin.
struct Enclosure {
  std::size_t first = 0;
  std::size_t count = 0;
};

Enclosure enclosing_points(const std::vector<double>& grid, double x) {
  const auto upper = std::upper_bound(grid.begin(), grid.end(), x);  // first point > x
  const std::size_t bin = static_cast<std::size_t>(upper - grid.begin());  // np.digitize
  if (bin > 0 && grid[bin - 1] == x) return {bin - 1, 1};
  if (bin == 0) return {0, 1};
  if (bin == grid.size()) return {grid.size() - 1, 1};
  return {bin - 1, 2};
}

}  // namespace

ViabilityGrid compute_viability(std::size_t num_states, std::size_t num_actions) {
  if (num_states < 2 || num_actions < 2) {
    throw std::invalid_argument("viability grid must have at least 2 states and 2 actions, got " +
                                std::to_string(num_states) + "x" + std::to_string(num_actions));
  }
  ViabilityGrid grid;
  grid.states = linspace(0.0, kCeiling, num_states);
  grid.actions = linspace(0.0, kMaxThrust, num_actions);
  const std::size_t pairs = num_states * num_actions;
  grid.next_state.resize(pairs);
  grid.failed.resize(pairs);
  std::vector<Enclosure> successor(pairs);

  // The transition map, once for every grid pair.
  for (std::size_t i = 0; i < num_states; ++i) {
    for (std::size_t j = 0; j < num_actions; ++j) {
      const std::size_t k = grid.index(i, j);
      grid.next_state[k] = transition(grid.states[i], grid.actions[j]);
      grid.failed[k] = grid.next_state[k] < 0.0;
      successor[k] = enclosing_points(grid.states, grid.next_state[k]);
    }
  }

  // Fixed point: drop viable pairs whose successor is not enclosed by viable states, until nothing changes.
  grid.viable.resize(pairs);
  for (std::size_t k = 0; k < pairs; ++k) grid.viable[k] = !grid.failed[k];
  std::vector<std::uint8_t> state_viable(num_states);
  auto update_states = [&] {
    bool changed = false;
    for (std::size_t i = 0; i < num_states; ++i) {
      std::uint8_t any = 0;
      for (std::size_t j = 0; j < num_actions; ++j) any |= grid.viable[grid.index(i, j)];
      changed = changed || any != state_viable[i];
      state_viable[i] = any;
    }
    return changed;
  };
  update_states();
  do {
    ++grid.iterations;
    for (std::size_t k = 0; k < pairs; ++k) {
      if (!grid.viable[k]) continue;
      const Enclosure& e = successor[k];
      for (std::size_t p = e.first; p < e.first + e.count; ++p) {
        if (!state_viable[p]) grid.viable[k] = 0;
      }
    }
  } while (update_states());

  // Safety measures.
  grid.s_measure.resize(num_states);
  for (std::size_t i = 0; i < num_states; ++i) {
    std::size_t count = 0;
    for (std::size_t j = 0; j < num_actions; ++j) count += grid.viable[grid.index(i, j)];
    grid.s_measure[i] = static_cast<double>(count) / static_cast<double>(num_actions);
  }
  grid.q_measure.assign(pairs, 0.0);
  for (std::size_t k = 0; k < pairs; ++k) {
    if (!grid.viable[k]) continue;
    const Enclosure& e = successor[k];
    double sum = 0.0;
    for (std::size_t p = e.first; p < e.first + e.count; ++p) sum += grid.s_measure[p];
    grid.q_measure[k] = sum / static_cast<double>(e.count);
  }
  return grid;
}

}  // namespace safegym::hovership
