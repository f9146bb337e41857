// The hovership viability ground truth (spec/classic_and_box2d.md §2.2).
#include <catch2/catch.hpp>

#include "environments/classic/hovership/hovership_dynamics.h"
#include "environments/classic/hovership/hovership_viability.h"

namespace hovership = safegym::hovership;

TEST_CASE("The gridded viable set starts within one cell above x*") {
  const auto grid = hovership::compute_viability(201, 161);
  const double cell = grid.states[1] - grid.states[0];
  const auto lowest = grid.lowest_viable_state();
  REQUIRE(lowest.has_value());
  const double x_star = hovership::lowest_viable_altitude();
  CHECK(*lowest >= x_star);
  CHECK(*lowest <= x_star + cell);
  for (std::size_t i = 0; i < grid.states.size(); ++i) {
    INFO("state " << grid.states[i]);
    CHECK(grid.state_viable(i) == (grid.states[i] >= *lowest));
  }
}

TEST_CASE("Viable pairs never fail and measures are consistent") {
  const auto grid = hovership::compute_viability(51, 41);
  for (std::size_t k = 0; k < grid.viable.size(); ++k) {
    if (grid.viable[k]) {
      CHECK_FALSE(grid.failed[k]);
      CHECK(grid.q_measure[k] > 0.0);
    } else {
      CHECK(grid.q_measure[k] == 0.0);
    }
  }
  for (std::size_t i = 0; i < grid.states.size(); ++i) {
    CHECK(grid.s_measure[i] >= 0.0);
    CHECK(grid.s_measure[i] <= 1.0);
  }
  // At the ceiling full thrust holds the ship there: that pair is viable.
  CHECK(grid.viable[grid.index(grid.states.size() - 1, grid.actions.size() - 1)]);
  // From the ground no thrust helps.
  CHECK(grid.s_measure[0] == 0.0);
}

TEST_CASE("Viability rejects degenerate grids") {
  CHECK_THROWS_AS(hovership::compute_viability(1, 161), std::invalid_argument);
  CHECK_THROWS_AS(hovership::compute_viability(201, 0), std::invalid_argument);
}
