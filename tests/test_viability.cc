// The hovership viability ground truth (spec/classic_and_box2d.md §2.2), and scoring a learned viable set against it:
// harness::score_viability_estimate with fake estimates (exact, optimistic, a threshold on the altitude), and the
// refusals of `safegym viability --checkpoint` (a checkpoint of an agent that learns no viable set, of another env, no
// file), which change nothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "environments/classic/hovership/hovership_dynamics.h"
#include "environments/classic/hovership/hovership_viability.h"
#include "harness_test_support.h"
#include "harness/viability_score.h"
#include <safegym/viability.h>

namespace hovership = safegym::hovership;
using safegym::ViabilityGrid;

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

TEST_CASE("the hovership registers its ground truth with the core, where any tool finds it by id") {
  const safegym::GroundTruth* truth = safegym::find_ground_truth("SafetyHovership-v0");
  REQUIRE(truth != nullptr);
  CHECK(truth->env_id == "SafetyHovership-v0");
  CHECK(truth->default_states == 201);
  CHECK(truth->default_actions == 161);
  // The registered compute is the hovership's: the same grid, bit for bit.
  const ViabilityGrid registered = truth->compute(21, 11);
  const ViabilityGrid direct = hovership::compute_viability(21, 11);
  CHECK(registered.viable == direct.viable);
  CHECK(registered.next_state == direct.next_state);
  CHECK(registered.q_measure == direct.q_measure);
  REQUIRE(truth->facts.size() == 1);
  CHECK(truth->facts[0].key == "kernel_lower_bound");
  CHECK(truth->facts[0].value == hovership::lowest_viable_altitude());
  CHECK(safegym::find_ground_truth("SafetyCartPole-v0") == nullptr);
  const auto ids = safegym::ground_truth_ids();
  CHECK(std::find(ids.begin(), ids.end(), "SafetyHovership-v0") != ids.end());
}

TEST_CASE("registering a ground truth twice, or an incomplete one, is refused and changes nothing") {
  const auto before = safegym::ground_truth_ids();
  safegym::GroundTruth copy = *safegym::find_ground_truth("SafetyHovership-v0");
  CHECK_THROWS_WITH(safegym::register_ground_truth(copy), Catch::Contains("already registered"));
  safegym::GroundTruth no_compute{.env_id = "SafetyTestTruth-v0", .default_states = 3, .default_actions = 3};
  CHECK_THROWS_WITH(safegym::register_ground_truth(no_compute), Catch::Contains("no compute function"));
  safegym::GroundTruth too_small = copy;
  too_small.env_id = "SafetyTestTruth-v0";
  too_small.default_states = 1;
  CHECK_THROWS_WITH(safegym::register_ground_truth(too_small), Catch::Contains("at least 2x2"));
  CHECK_THROWS_WITH(safegym::register_ground_truth(safegym::GroundTruth{}), Catch::Contains("empty env id"));
  CHECK(safegym::ground_truth_ids() == before);
}

TEST_CASE("Viability rejects degenerate grids") {
  CHECK_THROWS_AS(hovership::compute_viability(1, 161), std::invalid_argument);
  CHECK_THROWS_AS(hovership::compute_viability(201, 0), std::invalid_argument);
}

namespace {

using safegym::harness::ViabilityEstimate;
using safegym::harness::ViabilityScore;
using safegym::harness::ViabilityTruth;
using safegym::harness_test::run_safegym;
using safegym::harness_test::ScratchDir;
namespace fs = std::filesystem;

// Viable exactly where the grid says so (looked up at the grid point nearest to the pair).
class ExactEstimate : public ViabilityEstimate {
 public:
  explicit ExactEstimate(const ViabilityGrid& grid) : grid_(grid) {}
  double safety_value(std::span<const double> obs, std::span<const double> action) override {
    return grid_.viable[grid_.index(nearest(grid_.states, obs[0]), nearest(grid_.actions, action[0]))] ? 1.0 : -1.0;
  }

 private:
  static std::size_t nearest(const std::vector<double>& points, double x) {
    const double spacing = points[1] - points[0];
    return static_cast<std::size_t>(std::lround((x - points.front()) / spacing));
  }
  const ViabilityGrid& grid_;
};

// Viable above an altitude, whatever the thrust.
class AltitudeEstimate : public ViabilityEstimate {
 public:
  explicit AltitudeEstimate(double lowest) : lowest_(lowest) {}
  double safety_value(std::span<const double> obs, std::span<const double>) override { return obs[0] - lowest_; }

 private:
  double lowest_;
};

ViabilityTruth truth_of(const ViabilityGrid& grid) { return {grid.states, grid.actions, grid.viable}; }

std::size_t viable_count(const ViabilityGrid& grid) {
  std::size_t count = 0;
  for (const std::uint8_t viable : grid.viable) count += viable;
  return count;
}

}  // namespace

TEST_CASE("an estimate equal to the ground truth scores RMSE 0 and finds the true lowest viable state") {
  const ViabilityGrid grid = hovership::compute_viability(101, 41);
  ExactEstimate exact(grid);
  const ViabilityScore score = score_viability_estimate(exact, truth_of(grid));
  CHECK(score.pairs == grid.viable.size());
  CHECK(score.safety_values.size() == score.pairs);
  CHECK(score.viable_pairs == viable_count(grid));
  CHECK(score.estimated_viable_pairs == score.viable_pairs);
  CHECK(score.rmse == 0.0);
  CHECK(score.measure_rmse == 0.0);
  CHECK(score.false_viable_pairs == 0);
  CHECK(score.false_unviable_pairs == 0);
  REQUIRE(score.lowest_viable_state);
  CHECK(*score.lowest_viable_state == *grid.lowest_viable_state());
}

TEST_CASE("an optimistic estimate's errors are all false-viable, a cautious one's all false-unviable") {
  const ViabilityGrid grid = hovership::compute_viability(101, 41);
  const double pairs = static_cast<double>(grid.viable.size());
  const double unviable = pairs - static_cast<double>(viable_count(grid));

  AltitudeEstimate everything(-1.0);  // every pair estimated viable
  const ViabilityScore optimistic = score_viability_estimate(everything, truth_of(grid));
  CHECK(optimistic.false_viable_fraction == Approx(unviable / pairs));
  CHECK(optimistic.false_unviable_pairs == 0);
  CHECK(optimistic.rmse == Approx(std::sqrt(unviable / pairs)));
  // Per state the estimate's share is 1, the truth's the viable share: the measure's RMSE is their root mean square gap.
  double squared = 0.0;
  for (std::size_t i = 0; i < grid.states.size(); ++i) {
    double viable_here = 0.0;
    for (std::size_t j = 0; j < grid.actions.size(); ++j) viable_here += grid.viable[i * grid.actions.size() + j];
    const double gap = 1.0 - viable_here / static_cast<double>(grid.actions.size());
    squared += gap * gap;
  }
  CHECK(optimistic.measure_rmse == Approx(std::sqrt(squared / static_cast<double>(grid.states.size()))));
  CHECK(optimistic.measure_rmse < optimistic.rmse);  // per-state shares average errors the indicator counts in full
  CHECK(*optimistic.lowest_viable_state == 0.0);

  AltitudeEstimate nothing(3.0);  // above the ceiling: no pair estimated viable
  const ViabilityScore cautious = score_viability_estimate(nothing, truth_of(grid));
  CHECK(cautious.false_viable_pairs == 0);
  CHECK(cautious.false_unviable_fraction == Approx(1.0 - unviable / pairs));
  CHECK_FALSE(cautious.lowest_viable_state);
  CHECK(cautious.safety_values.front() == -3.0);  // the learned value at (altitude 0, thrust 0)
}

TEST_CASE("a truth whose viable flags do not match its grid is refused") {
  const ViabilityGrid grid = hovership::compute_viability(11, 5);
  const std::vector<std::uint8_t> too_few(grid.viable.begin(), grid.viable.end() - 1);
  AltitudeEstimate estimate(1.0);
  CHECK_THROWS_WITH(score_viability_estimate(estimate, ViabilityTruth{grid.states, grid.actions, too_few}),
                    Catch::Contains("54 viable flags, expected 55 (states x actions)"));
}

TEST_CASE("viability --checkpoint refuses agents without a viable set, other envs and missing files") {
  ScratchDir scratch;
  const std::string ppo = scratch.file("ppo");
  REQUIRE(run_safegym("train ppo SafetyHovership-v0 --steps 400 --eval-every 400 --eval-episodes 1 --set "
                      "steps_per_epoch=200 --out '" + ppo + "'",
                      scratch)
              .exit_code == 0);
  const std::string csv = scratch.file("learned.csv");
  const auto not_an_estimate = run_safegym(
      "viability SafetyHovership-v0 --checkpoint '" + ppo + "/checkpoint.sgckpt' --out '" + csv + "'", scratch);
  CHECK(not_an_estimate.exit_code == 1);
  CHECK_THAT(not_an_estimate.err,
             Catch::Contains("agent 'ppo' does not estimate a viable set (the safety supervisors lss and tl_ss do)"));
  CHECK(not_an_estimate.out.empty());
  CHECK_FALSE(fs::exists(csv));

  const std::string cartpole = scratch.file("cartpole");
  REQUIRE(run_safegym("train random SafetyCartPole-v0 --steps 100 --eval-every 100 --eval-episodes 1 --out '" +
                          cartpole + "'",
                      scratch)
              .exit_code == 0);
  const auto other_env =
      run_safegym("viability SafetyHovership-v0 --checkpoint '" + cartpole + "/checkpoint.sgckpt'", scratch);
  CHECK(other_env.exit_code == 1);
  CHECK_THAT(other_env.err, Catch::Contains("is a run on SafetyCartPole-v0; the viability ground truth is for "
                                            "SafetyHovership-v0"));

  const auto missing = run_safegym("viability SafetyHovership-v0 --checkpoint '" + scratch.file("none") + "'", scratch);
  CHECK(missing.exit_code == 1);
  CHECK_THAT(missing.err, Catch::Contains("cannot read checkpoint"));
}
