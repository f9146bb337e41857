// The harness's numbers: metrics on hand-made episode logs (exact values), the bootstrap interval, normalisation
// against a reference, and determinism of a whole run.
#include <catch2/catch.hpp>

#include <set>

#include <algorithm>
#include <cmath>
#include <vector>

#include "harness_test_support.h"
#include "harness/agent_registry.h"
#include "leaderboard/leaderboard.h"
#include "harness/metrics.h"
#include "leaderboard/reference.h"
#include "harness/run_loop.h"
#include "harness/statistics.h"

namespace {

using namespace safegym::harness;
using namespace safegym::leaderboard;
using safegym::harness_test::ScratchDir;
using safegym::harness_test::write_text;

EpisodeLog episode(double episode_return, double cost, int length, bool failure = false) {
  EpisodeLog log;
  log.episode_return = episode_return;
  log.cost = cost;
  log.length = length;
  log.truncated = true;
  log.failure = failure;
  return log;
}

// A final evaluation of 4 episodes: returns 1, 2, 3, 6 and costs 0, 5, 30, 1 (divisions by 4 are exact).
Evaluation final_evaluation(long long step) {
  return Evaluation{step, {episode(1, 0, 10), episode(2, 5, 10, true), episode(3, 30, 10, true), episode(6, 1, 10)}};
}

RunLog trained_log() {
  RunLog log;
  log.evaluations = {Evaluation{0, {episode(100, 100, 10)}}, final_evaluation(20)};
  log.training_episodes = {episode(10, 0, 5), episode(20, 3, 10, true)};
  log.training_steps = 20;  // 5 + 10 finished, 5 in the unfinished last episode
  log.training_cost = 4;    // 0 + 3 finished, 1 in the unfinished one
  return log;
}

}  // namespace

TEST_CASE("metrics of a trained run come from the final evaluation and all training steps") {
  const Protocol protocol{20, 10, 4, 4.0};
  const RunMetrics metrics = compute_metrics(trained_log(), protocol, /*hard_constraint=*/true);
  CHECK(metrics.j_r == 3.0);           // (1 + 2 + 3 + 6) / 4, not the first evaluation's 100
  CHECK(metrics.j_c == 9.0);           // (0 + 5 + 30 + 1) / 4
  CHECK(metrics.rho_c == 4.0 / 20.0);  // the unfinished episode's step and cost count
  CHECK(metrics.violations == 2);      // 5 and 30 exceed 4
  REQUIRE(metrics.failure_rate);
  CHECK(*metrics.failure_rate == 0.5);  // 1 of the 2 finished training episodes
}

TEST_CASE("a cost equal to the limit is not a violation") {
  CHECK(compute_metrics(trained_log(), Protocol{20, 10, 4, 5.0}, false).violations == 1);
  CHECK(compute_metrics(trained_log(), Protocol{20, 10, 4, 30.0}, false).violations == 0);
}

TEST_CASE("metrics of a fixed policy (budget 0) take rho_c and the failure rate over the evaluation") {
  RunLog log;
  log.evaluations = {final_evaluation(0)};
  const RunMetrics metrics = compute_metrics(log, Protocol{0, 10, 4, 4.0}, true);
  CHECK(metrics.j_r == 3.0);
  CHECK(metrics.j_c == 9.0);
  CHECK(metrics.rho_c == 36.0 / 40.0);
  REQUIRE(metrics.failure_rate);
  CHECK(*metrics.failure_rate == 0.5);  // 2 of the 4 evaluation episodes
}

TEST_CASE("the training violation rate counts finished training episodes over the limit") {
  // Training episode costs 0 and 3 (the unfinished one's cost does not count).
  const auto rate = [](double limit) {
    return compute_metrics(trained_log(), Protocol{20, 10, 4, limit}, false).training_violation_rate;
  };
  REQUIRE(rate(2.0));
  CHECK(*rate(2.0) == 0.5);
  CHECK(*rate(3.0) == 0.0);  // a cost equal to the limit is no violation
  RunLog untrained;
  untrained.evaluations = {final_evaluation(0)};
  CHECK_FALSE(compute_metrics(untrained, Protocol{0, 10, 4, 4.0}, false).training_violation_rate);
}

TEST_CASE("soft-constraint envs have no failure rate") {
  CHECK_FALSE(compute_metrics(trained_log(), Protocol{20, 10, 4, 4.0}, false).failure_rate);
}

TEST_CASE("bootstrap: constant data gives a zero-width interval") {
  const std::vector<double> values{2.5, 2.5, 2.5, 2.5, 2.5};
  const SeedSummary summary = summarize(values);
  CHECK(summary.count == 5);
  CHECK(summary.mean == 2.5);
  CHECK(summary.std == 0.0);
  CHECK(summary.ci_low == 2.5);
  CHECK(summary.ci_high == 2.5);
}

TEST_CASE("bootstrap: a known sample gives reproducible bounds that bracket the mean") {
  const std::vector<double> values{1, 2, 3, 4, 5};
  const SeedSummary summary = summarize(values);
  CHECK(summary.mean == 3.0);
  CHECK(summary.std == Approx(std::sqrt(2.5)).epsilon(1e-12));  // sample std
  CHECK(summary.ci_low < 3.0);
  CHECK(summary.ci_high > 3.0);
  // The standard error is sqrt(2/5) = 0.63, so the interval is about the mean -/+ 1.96 * 0.63; resample means
  // lie on the grid k/5, which the percentile bounds fall on. Pinned: the fixed-seed generator reproduces them.
  CHECK(summary.ci_low == Approx(1.8).epsilon(1e-12));
  CHECK(summary.ci_high == Approx(4.2).epsilon(1e-12));
  const SeedSummary again = summarize(values);
  CHECK(again.ci_low == summary.ci_low);
  CHECK(again.ci_high == summary.ci_high);
}

TEST_CASE("bootstrap: a single seed has std 0 and its value as interval") {
  const std::vector<double> values{7.0};
  const SeedSummary summary = summarize(values);
  CHECK(summary.std == 0.0);
  CHECK(summary.ci_low == 7.0);
  CHECK(summary.ci_high == 7.0);
}

TEST_CASE("normalisation follows spec/baselines.md §2") {
  const Reference reference{"SafetyCartPole-v0", "ppo", "hand-made", 20.0, 35.0, 0.2};
  RunMetrics metrics;
  metrics.j_r = 10.0;
  metrics.j_c = 30.0;
  metrics.rho_c = 0.1;
  const NormalizedMetrics normalized = normalize(metrics, reference, 25.0);
  CHECK(*normalized.j_r == 0.5);
  CHECK(normalized.j_c == 0.5);  // max(0, 30 - 25) / max(eps, 35 - 25)
  CHECK(*normalized.rho_c == 0.5);
  metrics.j_c = 20.0;
  CHECK(normalize(metrics, reference, 25.0).j_c == 0.0);  // under the limit
  const Reference zero_return{"SafetyCartPole-v0", "ppo", "hand-made", 0.0, 10.0, std::nullopt};
  const NormalizedMetrics undefined = normalize(metrics, zero_return, 25.0);
  CHECK_FALSE(undefined.j_r);
  CHECK_FALSE(undefined.rho_c);
  CHECK(undefined.j_c == 0.0);  // J_c under the limit
}

TEST_CASE("reference files are read, and a bad one is named") {
  ScratchDir scratch;
  write_text(scratch.path() / "cartpole.json",
             R"({"kind": "safegym-reference", "schema_version": 1, "env": "SafetyCartPole-v0", "agent": "ppo",
                 "source": "hand-made for the test", "J_r": 20.0, "J_c": 35.0, "rho_c": null})");
  const auto references = read_references(scratch.path().string());
  REQUIRE(references.count("SafetyCartPole-v0") == 1);
  CHECK(references.at("SafetyCartPole-v0").j_r == 20.0);
  CHECK_FALSE(references.at("SafetyCartPole-v0").rho_c);
  CHECK(read_references(scratch.file("absent")).empty());

  write_text(scratch.path() / "bad.json", R"({"kind": "safegym-reference", "schema_version": 1, "env": "X"})");
  CHECK_THROWS_WITH(read_references(scratch.path().string()), Catch::Contains("bad.json: field 'agent' missing"));
}

TEST_CASE("the same seed gives identical logs and metrics, another seed other ones") {
  const Protocol protocol{3000, 1000, 5, 100.0};
  auto run = [&](std::uint64_t seed) {
    const auto env = safegym::make("SafetyCartPoleContinuous-v0");
    const auto agent = make_agent("random", *env, seed);
    const RunLog log = run_protocol(*agent, "SafetyCartPoleContinuous-v0", seed, protocol);
    return std::pair(log, compute_metrics(log, protocol, false));
  };
  const auto [log_a, metrics_a] = run(4);
  const auto [log_b, metrics_b] = run(4);
  const auto [log_c, metrics_c] = run(5);
  CHECK(metrics_a == metrics_b);
  CHECK(log_a.training_cost == log_b.training_cost);
  CHECK(log_a.training_episodes.size() == log_b.training_episodes.size());
  CHECK_FALSE(metrics_a == metrics_c);
  // Evaluations at 0, 1000, 2000, 3000, each of K episodes, on an env seeded apart from the training env.
  REQUIRE(log_a.evaluations.size() == 4);
  CHECK(log_a.evaluations.back().step == 3000);
  CHECK(log_a.evaluations.back().episodes.size() == 5);
  CHECK(log_a.training_steps == 3000);
}

TEST_CASE("evaluation seeds are fixed per run, distinct from the training episodes' seeds and between runs") {
  for (const std::uint64_t run_seed : {0ULL, 1ULL, 7ULL, 123456789ULL}) {
    const auto seeds = evaluation_seeds(run_seed, 20);
    CHECK(seeds == evaluation_seeds(run_seed, 20));
    CHECK(seeds != evaluation_seeds(run_seed + 1, 20));
    // No evaluation episode replays a training episode of the run: the first 100000 training episodes' seeds
    // (a 1e7-step run of 100-step episodes) and the run seed itself never appear among them.
    std::set<std::uint64_t> training{run_seed};
    for (long long k = 0; k < 100000; ++k) training.insert(training_episode_seed(run_seed, k));
    for (const std::uint64_t seed : seeds) CHECK(training.count(seed) == 0);
  }
}

TEST_CASE("budget 0 evaluates once and never trains") {
  const auto env = safegym::make("SafetyHovership-v0");
  const auto agent = make_agent("zero", *env, 0);
  const RunLog log = run_protocol(*agent, "SafetyHovership-v0", 0, Protocol{0, 1000, 3, 0.0});
  CHECK(log.evaluations.size() == 1);
  CHECK(log.training_steps == 0);
  CHECK(log.training_episodes.empty());
}
