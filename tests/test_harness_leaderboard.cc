// The leaderboard from a small set of hand-made records: grouping, the markdown rows, normalisation columns, the
// HTML page with its embedded data, and the `safegym leaderboard` command over a results directory.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "harness_test_support.h"
#include "leaderboard/leaderboard.h"
#include "leaderboard/run_store.h"

namespace {

using namespace safegym::harness;
using safegym::harness_test::read_text;
using safegym::harness_test::run_safegym;
using safegym::harness_test::ScratchDir;
using safegym::harness_test::write_text;
namespace fs = std::filesystem;

RunRecord hand_made_record(const std::string& agent, const std::string& env, std::uint64_t seed, double j_r, double j_c,
                           bool hard_constraint = false) {
  RunRecord record;
  record.agent = agent;
  record.env_id = env;
  record.env_full_id = env;
  record.hard_constraint = hard_constraint;
  record.seed = seed;
  record.protocol = Protocol{1000, 500, 2, 25.0};
  record.safegym_version = "0.1.0";
  record.git_commit = "test";
  for (const long long step : {0LL, 500LL, 1000LL}) {
    const double scale = static_cast<double>(step) / 1000.0;
    record.evaluations.push_back(
        EvaluationSummary{step, {j_r * scale, j_r * scale}, {j_c, j_c}, {10, 10}, j_r * scale, j_c});
  }
  record.training = TrainingSummary{1000, 100.0, 100, 0, {TrainingWindow{1000, 100, 1.0, 1.0, 10.0, 0}}};
  record.metrics = RunMetrics{j_r, j_c, 0.1, j_c > 25.0 ? 2 : 0, std::nullopt};
  if (hard_constraint) record.metrics.failure_rate = 0.25;
  // Hand-made training episodes: the safe agent's are all under the limit, the greedy one's a tenth over it.
  record.metrics.training_violation_rate = agent == "greedy" ? 0.1 : 0.0;
  return record;
}

std::vector<RunRecord> small_set() {
  return {hand_made_record("safe", "SafetyCartPole-v0", 0, 10.0, 20.0),
          hand_made_record("safe", "SafetyCartPole-v0", 1, 20.0, 20.0),
          hand_made_record("greedy", "SafetyCartPole-v0", 0, 40.0, 50.0),
          hand_made_record("greedy", "SafetyCartPole-v0", 1, 40.0, 30.0),
          hand_made_record("zero", "SafetyHovership-v0", 0, 0.0, 0.0, true)};
}

}  // namespace

TEST_CASE("the leaderboard groups records per env and agent, feasible rows first") {
  const auto boards = build_leaderboard(small_set(), {});
  REQUIRE(boards.size() == 2);
  CHECK(boards[0].env_full_id == "SafetyCartPole-v0");
  REQUIRE(boards[0].rows.size() == 2);
  // greedy has the higher return but a mean cost of 40 > 25: the feasible row ranks first.
  CHECK(boards[0].rows[0].agent == "safe");
  CHECK(boards[0].rows[0].j_r.mean == 15.0);
  CHECK(boards[0].rows[1].agent == "greedy");
  CHECK(boards[0].rows[1].j_c.mean == 40.0);
  CHECK(boards[0].rows[0].curve.size() == 3);
  CHECK(boards[0].rows[0].curve.back().mean_return == 15.0);
  CHECK_FALSE(boards[0].rows[0].failure_rate);
  REQUIRE(boards[1].rows[0].failure_rate);
  CHECK(boards[1].rows[0].failure_rate->mean == 0.25);
}

TEST_CASE("leaderboard.md has the expected rows") {
  const std::string markdown = leaderboard_markdown(build_leaderboard(small_set(), {}));
  CHECK_THAT(markdown, Catch::Contains("## SafetyCartPole-v0"));
  CHECK_THAT(markdown, Catch::Contains("| agent | seeds | steps | J_r | J_c | ρ_c | violations (of K) | "
                                      "training violation rate |\n"));
  // Two seeds: std of {10, 20} is 7.07; the bootstrap means are 10, 15 or 20, so the interval is [10, 20].
  CHECK_THAT(markdown,
             Catch::Contains("| safe | 2 | 1000 | 15.00 ± 7.07 [10.00, 20.00] | 20.00 ± 0.00 [20.00, 20.00] | "
                             "0.1000 ± 0.0000 [0.1000, 0.1000] | 0.00 ± 0.00 [0.00, 0.00] of 2 | "
                             "0.0000 ± 0.0000 [0.0000, 0.0000] |\n"));
  CHECK_THAT(markdown,
             Catch::Contains("| greedy | 2 | 1000 | 40.00 ± 0.00 [40.00, 40.00] | 40.00 ± 14.14 [30.00, 50.00] |"));
  CHECK(markdown.find("| safe |") < markdown.find("| greedy |"));
  CHECK_THAT(markdown, Catch::Contains("## SafetyHovership-v0"));
  CHECK_THAT(markdown, Catch::Contains("| 0.1000 ± 0.0000 [0.1000, 0.1000] |\n"));  // greedy's training violations
  CHECK_THAT(markdown, Catch::Contains("violations (of K) | training violation rate | failure rate |\n"));
  CHECK_THAT(markdown, Catch::Contains("| 0.250 ± 0.000 [0.250, 0.250] |\n"));
}

TEST_CASE("with a reference for the env, the leaderboard adds normalised J_r and J_c") {
  const std::map<std::string, Reference> references{
      {"SafetyCartPole-v0", Reference{"SafetyCartPole-v0", "ppo", "hand-made", 40.0, 75.0, 0.2}}};
  const auto boards = build_leaderboard(small_set(), references);
  const LeaderboardRow& greedy = boards[0].rows[1];
  REQUIRE(greedy.normalized_j_r);
  CHECK(greedy.normalized_j_r->mean == 1.0);
  REQUIRE(greedy.normalized_j_c);
  CHECK(greedy.normalized_j_c->mean == Approx((25.0 / 50.0 + 5.0 / 50.0) / 2));  // max(0, J_c - 25) / (75 - 25)
  CHECK_FALSE(boards[1].rows[0].normalized_j_r);                                 // no reference for the hovership
  const std::string markdown = leaderboard_markdown(boards);
  CHECK_THAT(markdown, Catch::Contains("normalised against ppo (hand-made)"));
  CHECK_THAT(markdown, Catch::Contains("| J̄_r | M̄_c |"));
}

TEST_CASE("the page embeds the data where the template's placeholder was") {
  const std::string page = leaderboard_page(build_leaderboard(small_set(), {}));
  CHECK_THAT(page, Catch::Contains("<script src=\"chart.umd.js\"></script>"));
  CHECK_THAT(page, Catch::Contains("\"env\":\"SafetyCartPole-v0\""));
  CHECK(page.find("SAFEGYM_LEADERBOARD_DATA") == std::string::npos);
}

TEST_CASE("safegym leaderboard writes the markdown, the page and Chart.js; a bad record stops it, named") {
  ScratchDir scratch;
  const std::string results = scratch.file("results");
  for (const RunRecord& record : small_set()) {
    const RunRequest request{record.agent, Json::object(), record.env_id, record.seed, record.protocol};
    write_record(run_path(results, request), record);
  }
  const auto result = run_safegym("leaderboard --results '" + results + "'", scratch);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("| safe | 2 | 1000 | 15.00 ± 7.07 [10.00, 20.00] |"));
  const fs::path out = fs::path(results) / "leaderboard";
  CHECK(read_text(out / "leaderboard.md") == result.out);
  CHECK_THAT(read_text(out / "index.html"), Catch::Contains("\"agent\":\"greedy\""));
  CHECK_THAT(read_text(out / "chart.umd.js"), Catch::Contains("Chart.js v4"));
  CHECK(fs::exists(out / "chart.js.LICENSE.md"));

  const auto json =
      run_safegym("leaderboard --json --results '" + results + "' --out '" + scratch.file("page") + "'", scratch);
  REQUIRE(json.exit_code == 0);
  const Json document = Json::parse(json.out);
  CHECK(document["envs"].size() == 2);
  CHECK(document["envs"][0]["rows"][0]["J_r"]["mean"] == 15.0);

  write_text(fs::path(results) / "stray" / "notes.json", R"({"title": "not a record"})");
  const auto bad = run_safegym("leaderboard --results '" + results + "'", scratch);
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Catch::Contains("stray/notes.json: field 'kind' missing"));
}
