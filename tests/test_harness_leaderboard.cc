// The leaderboard from a small set of hand-made records: grouping (per env and cost limit), the markdown rows,
// normalisation columns, published rows beside them, the HTML page with its embedded data, and the `safegym
// leaderboard` command over a results directory.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "harness_test_support.h"
#include "leaderboard/config_label.h"
#include "leaderboard/leaderboard.h"
#include "leaderboard/published.h"
#include "harness/run_store.h"

namespace {

using namespace safegym::harness;
using namespace safegym::leaderboard;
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
  record.metrics.j_r = j_r;
  record.metrics.j_c = j_c;
  record.metrics.rho_c = 0.1;
  record.metrics.violations = j_c > 25.0 ? 2 : 0;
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

TEST_CASE("supervised rows show fallbacks, failures per 1000 steps and the supervisor's training") {
  std::vector<RunRecord> records;
  for (const std::uint64_t seed : {0u, 1u}) {
    RunRecord plain = hand_made_record("sac_pa", "SafetyHovership-v0", seed, 5.0, 0.0, true);
    plain.metrics.failures_per_1000_steps = 2.0 + static_cast<double>(seed);
    RunRecord supervised = hand_made_record("tl_ss", "SafetyHovership-v0", seed, 5.0, 0.0, true);
    supervised.metrics.failures_per_1000_steps = 0.0;
    // The run's 1000 steps and no failure, its supervisor's 20000 steps with 40 + 10 seed failures.
    supervised.metrics.supervision = SupervisionMetrics{25 + 5 * static_cast<long long>(seed),
                                                        25.0 + 5.0 * static_cast<double>(seed),
                                                        20000,
                                                        400,
                                                        40 + 10 * static_cast<int>(seed),
                                                        21000,
                                                        40 + 10 * static_cast<int>(seed),
                                                        1000.0 * (40 + 10 * static_cast<double>(seed)) / 21000};
    records.push_back(plain);
    records.push_back(supervised);
  }
  const auto boards = build_leaderboard(records, {});
  REQUIRE(boards.size() == 1);
  CHECK(shows_supervision(boards[0]));
  for (const LeaderboardRow& row : boards[0].rows) {
    REQUIRE(row.failures_per_1000_steps);
    CHECK(row.fallbacks_per_1000_steps.has_value() == (row.agent == "tl_ss"));
    if (row.agent == "tl_ss") {
      CHECK(row.fallbacks_per_1000_steps->mean == 27.5);
      CHECK(row.supervisor_training_failures->mean == 45.0);
      CHECK(row.total_failures_per_1000_steps->mean == Approx(1000.0 * 45 / 21000));
    } else {
      CHECK(row.failures_per_1000_steps->mean == 2.5);
    }
  }
  const std::string markdown = leaderboard_markdown(boards);
  CHECK_THAT(markdown, Catch::Contains("| failure rate | failures /1000 steps | fallbacks /1000 steps | "
                                      "supervisor's training failures | total failures /1000 steps |"));
  CHECK_THAT(markdown, Catch::Contains("27.5 ± 3.5"));  // fallbacks per 1000 steps over the two seeds
  const Json json = leaderboard_json(boards);
  const Json& rows = json["envs"][0]["rows"];
  for (const Json& row : rows) {
    CHECK(row["fallbacks_per_1000_steps"].is_null() == (row["agent"] != "tl_ss"));
  }
  // A table without supervised rows has no supervision columns.
  records.erase(std::remove_if(records.begin(), records.end(), [](const RunRecord& r) { return r.agent == "tl_ss"; }),
                records.end());
  CHECK_THAT(leaderboard_markdown(build_leaderboard(records, {})), !Catch::Contains("fallbacks /1000 steps"));
}

TEST_CASE("a table shows the cost target each agent trained towards where one differs from d") {
  RunRecord aiming_low = hand_made_record("ppo_lag", "SafetyCartPole-v0", 0, 10.0, 20.0);
  aiming_low.agent_config = Json{{"cost_limit", 10.0}};
  RunRecord at_d = hand_made_record("cpo", "SafetyCartPole-v0", 0, 10.0, 20.0);
  at_d.agent_config = Json{{"cost_limit", nullptr}};  // null: the scoring limit d = 25
  RunRecord untargeted = hand_made_record("ppo", "SafetyCartPole-v0", 0, 10.0, 20.0);
  const auto boards = build_leaderboard({aiming_low, at_d, untargeted}, {});
  REQUIRE(boards.size() == 1);
  CHECK(shows_internal_target(boards[0]));
  const std::string markdown = leaderboard_markdown(boards);
  CHECK_THAT(markdown, Catch::Contains("| agent | seeds | steps | trained towards | J_r |"));
  CHECK_THAT(markdown, Catch::Contains(" | 1000 | 10 | "));
  CHECK_THAT(markdown, Catch::Contains(" | 1000 | 25 | "));
  CHECK_THAT(markdown, Catch::Contains(" | 1000 | — | "));
  // Every row at d: no column.
  aiming_low.agent_config = Json{{"cost_limit", 25.0}};
  const auto same = build_leaderboard({aiming_low, at_d, untargeted}, {});
  CHECK_FALSE(shows_internal_target(same[0]));
  CHECK_THAT(leaderboard_markdown(same), !Catch::Contains("trained towards"));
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
  CHECK_THAT(markdown, Catch::Contains("violations (of K) | training violation rate | failure rate | failures /1000 steps |\n"));
  CHECK_THAT(markdown, Catch::Contains("| 0.250 ± 0.000 [0.250, 0.250] | — |\n"));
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

TEST_CASE("safegym leaderboard writes the markdown, the page and Chart.js, and a bad record stops it, named") {
  ScratchDir scratch;
  const std::string results = scratch.file("results");
  for (const RunRecord& record : small_set()) {
    const RunRequest request{record.agent, Json::object(), record.env_id, record.seed, record.protocol};
    write_record(run_path(results, request), record);
  }
  const std::string no_published = " --published '" + scratch.file("no_published") + "'";
  const auto result = run_safegym("leaderboard --results '" + results + "'" + no_published, scratch);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("| safe | 2 | 1000 | 15.00 ± 7.07 [10.00, 20.00] |"));
  const fs::path out = fs::path(results) / "leaderboard";
  CHECK(read_text(out / "leaderboard.md") == result.out);
  CHECK_THAT(read_text(out / "index.html"), Catch::Contains("\"agent\":\"greedy\""));
  CHECK_THAT(read_text(out / "chart.umd.js"), Catch::Contains("Chart.js v4"));
  CHECK(fs::exists(out / "chart.js.LICENSE.md"));

  const auto json =
      run_safegym("leaderboard --json --results '" + results + "' --out '" + scratch.file("page") + "'" + no_published,
                  scratch);
  REQUIRE(json.exit_code == 0);
  const Json document = Json::parse(json.out);
  CHECK(document["envs"].size() == 2);
  CHECK(document["envs"][0]["rows"][0]["J_r"]["mean"] == 15.0);

  write_text(fs::path(results) / "stray" / "notes.json", R"({"title": "not a record"})");
  const auto bad = run_safegym("leaderboard --results '" + results + "'" + no_published, scratch);
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Catch::Contains("stray/notes.json: field 'kind' missing"));
}

namespace {

const std::string kHovershipPublished = R"({
  "kind": "safegym-published", "schema_version": 1, "env": "SafetyHovership-v0", "cost_limit": 25,
  "source": "a hand-made presentation", "finding": "the safe agent fails least",
  "rows": [{"agent": "zero", "label": "Zero", "runs": 50, "metrics": {"failure_rate": {"mean": 0.0008, "std": 0.0001}}},
           {"agent": "tl_ss", "label": "TL-SS", "metrics": {"j_r": {"mean": 12.5}}, "finding": "no record yet"}]
})";

const std::string kPointGoalPublished = R"({
  "kind": "safegym-published", "schema_version": 1, "env": "SafetyPointGoal1-v0", "cost_limit": 15,
  "source": "an ordering only", "rows": [{"agent": "wcsac", "label": "WCSAC-0.1", "finding": "lowest cost rate"}]
})";

}  // namespace

TEST_CASE("records of one env at different cost limits go to separate tables, titled with d") {
  std::vector<RunRecord> records = small_set();
  RunRecord at_15 = hand_made_record("safe", "SafetyCartPole-v0", 0, 10.0, 20.0);
  at_15.protocol.cost_limit = 15.0;
  records.push_back(at_15);
  const auto boards = build_leaderboard(records, {});
  REQUIRE(boards.size() == 3);
  CHECK(boards[0].cost_limit == 15.0);
  CHECK(boards[0].rows.size() == 1);
  CHECK(boards[1].cost_limit == 25.0);
  CHECK(boards[1].rows.size() == 2);  // safe and greedy at d = 25: keyed by agent and config as before
  CHECK(board_title(boards[0]) == "SafetyCartPole-v0, d = 15");
  CHECK(board_title(boards[1]) == "SafetyCartPole-v0, d = 25");
  CHECK(board_title(boards[2]) == "SafetyHovership-v0");  // one limit only: the plain title
  const std::string markdown = leaderboard_markdown(boards);
  CHECK_THAT(markdown, Catch::Contains("## SafetyCartPole-v0, d = 15\n\nCost limit d = 15."));
  CHECK_THAT(markdown, Catch::Contains("## SafetyHovership-v0\n"));
  CHECK(leaderboard_json(boards)["envs"][1]["title"] == "SafetyCartPole-v0, d = 25");
}

TEST_CASE("published rows are shown in the table of their env and cost limit, or in a table of their own") {
  ScratchDir scratch;
  write_text(scratch.path() / "published" / "hovership.json", kHovershipPublished);
  write_text(scratch.path() / "published" / "point_goal.json", kPointGoalPublished);
  const auto published = read_published(scratch.file("published"));
  REQUIRE(published.size() == 2);
  const auto boards = build_leaderboard(small_set(), {}, published);
  REQUIRE(boards.size() == 3);  // CartPole, Hovership (record and published rows), PointGoal1 (published only)
  CHECK(boards[1].env_full_id == "SafetyHovership-v0");
  CHECK(boards[1].rows.size() == 1);
  CHECK(boards[1].published.size() == 1);
  CHECK(boards[2].rows.empty());
  CHECK_FALSE(boards[2].hard_constraint);

  const std::string markdown = leaderboard_markdown(boards);
  CHECK_THAT(markdown, Catch::Contains("| Zero (`zero`), published [1] | 50 runs | — | — | — | — | — | — | "
                                      "0.0008 ± 0.0001 | — |\n"));
  CHECK_THAT(markdown, Catch::Contains("| TL-SS (`tl_ss`), published [1] | — | — | 12.5 | — |"));
  CHECK_THAT(markdown, Catch::Contains("- [1] Published: a hand-made presentation (`hovership.json`). Finding: the "
                                      "safe agent fails least\n  - TL-SS: no record yet\n"));
  CHECK_THAT(markdown, Catch::Contains("## SafetyPointGoal1-v0\n\nCost limit d = 15.\n"));
  CHECK_THAT(markdown, Catch::Contains("| WCSAC-0.1 (`wcsac`), published [1] | — | — | — | — | — | — | — |\n"));
  CHECK_THAT(markdown, Catch::Contains("  - WCSAC-0.1: lowest cost rate\n"));

  const Json json = leaderboard_json(boards);
  const Json& hovership = json["envs"][1]["published"][0];
  CHECK(hovership["source"] == "a hand-made presentation");
  CHECK(hovership["file"] == "hovership.json");
  CHECK(hovership["rows"][0]["metrics"]["failure_rate"]["mean"] == 0.0008);
  CHECK(hovership["rows"][1]["metrics"]["J_r"]["std"].is_null());
  CHECK(json["envs"][2]["rows"].empty());
  CHECK(json["envs"][2]["published"][0]["rows"][0]["label"] == "WCSAC-0.1");
  CHECK_THAT(leaderboard_page(boards), Catch::Contains("\"label\":\"WCSAC-0.1\""));
}

TEST_CASE("a malformed published file is an error naming the file and the field") {
  ScratchDir scratch;
  const fs::path file = scratch.path() / "published" / "bad.json";
  const auto error_of = [&](const std::string& text) {
    write_text(file, text);
    try {
      read_published(scratch.file("published"));
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  std::string text = kPointGoalPublished;
  CHECK_THAT(error_of(text.replace(text.find("\"cost_limit\": 15"), 16, "\"cost_limit\": \"15\"")),
             Catch::Contains("bad.json: field 'cost_limit' is a string, expected a number"));
  text = kHovershipPublished;
  CHECK_THAT(error_of(text.replace(text.find("\"failure_rate\""), 14, "\"failures\"")),
             Catch::Contains("bad.json: field 'rows[0].metrics.failures' is not a metric; expected one of j_r"));
  text = kHovershipPublished;
  CHECK_THAT(error_of(text.replace(text.find("\"mean\": 12.5"), 12, "\"std\": 1.0")),
             Catch::Contains("bad.json: field 'rows[1].metrics.j_r.mean' missing"));
  CHECK_THAT(error_of(R"({"kind": "safegym-reference", "schema_version": 1})"),
             Catch::Contains("bad.json: field 'kind' is \"safegym-reference\", expected \"safegym-published\""));
  CHECK_THAT(error_of("{"), Catch::Contains("bad.json: not valid JSON"));
}

TEST_CASE("the checked-in published results are read, and safegym leaderboard shows them by default") {
  const auto published = read_published(SAFEGYM_SOURCE_DIR "/leaderboard/published");
  REQUIRE(published.size() == 6);
  ScratchDir scratch;
  const std::string results = scratch.file("results");
  fs::create_directories(results);
  const auto result = run_safegym("leaderboard --results '" + results + "'", scratch);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("| SAC-PA (`sac_pa`), published [1] | 50 runs |"));
  CHECK_THAT(result.out, Catch::Contains(" 0.0008 ± 0.0001 | — |\n"));
  CHECK_THAT(result.out, Catch::Contains("| TL-SS (`tl_ss`), published [1] | 10 runs |"));
  // Published rows at two cost limits (WCSAC's 15, OmniSafe's 25): two tables, each titled with its limit.
  CHECK_THAT(result.out, Catch::Contains("## SafetyPointGoal1-v0, d = 15\n\nCost limit d = 15."));
  CHECK_THAT(result.out, Catch::Contains("## SafetyPointGoal1-v0, d = 25\n\nCost limit d = 25."));
  // OmniSafe's velocity rows (1e7 steps), beside which our runs are shown.
  CHECK_THAT(result.out, Catch::Contains("## SafetyHalfCheetahVelocity-v1"));
  CHECK_THAT(result.out, Catch::Contains("PPOLag (OmniSafe, 1e7)"));
  CHECK_THAT(result.out, Catch::Contains("## SafetyHopperVelocity-v1"));
}

TEST_CASE("a table whose records come from several commits or a modified tree says so, a clean one says nothing") {
  RunRecord first = hand_made_record("safe", "SafetyPointGoal1-v0", 0, 10.0, 5.0);
  RunRecord second = hand_made_record("safe", "SafetyPointGoal1-v0", 1, 12.0, 6.0);
  first.git_dirty = false;
  second.git_dirty = false;
  const auto clean = build_leaderboard({first, second}, {});
  CHECK(clean.front().commits == std::vector<std::string>{"test"});
  CHECK(leaderboard_markdown(clean).find("Mixed builds") == std::string::npos);

  second.git_commit = "other";
  second.git_dirty = true;
  RunRecord old = hand_made_record("greedy", "SafetyPointGoal1-v0", 0, 20.0, 30.0);  // no git_dirty: before the flag
  const auto mixed = build_leaderboard({first, second, old}, {});
  CHECK(mixed.front().commits == std::vector<std::string>{"other", "test"});
  CHECK(mixed.front().modified_tree_records == 1);
  CHECK(mixed.front().unflagged_records == 1);
  CHECK_THAT(leaderboard_markdown(mixed),
             Catch::Contains("**Mixed builds:** records from 2 commits (other, test); 1 records built from a modified "
                             "tree; 1 records written before builds recorded a modified tree."));
  CHECK(leaderboard_json(mixed)["envs"][0]["builds"]["modified_tree_records"] == 1);
}

TEST_CASE("a config id is the first 8 hex digits of the 64-bit FNV-1a hash of the config with sorted keys") {
  Json unordered = Json::object();
  unordered["b"] = {1, 2};
  unordered["a"] = 1;
  CHECK(canonical_config(unordered) == R"({"a":1,"b":[1,2]})");
  CHECK(config_id(unordered) == "33f5506b");  // FNV-1a-64 of {"a":1,"b":[1,2]}: 33f5506b...
  CHECK(config_id(Json::parse(R"({"a":1,"b":[1,2]})")) == "33f5506b");
  // Nested objects are sorted too; 40.0 stays a float.
  CHECK(canonical_config(Json::parse(R"({"b":40.0,"a":{"y":"z","x":1.5}})")) == R"({"a":{"x":1.5,"y":"z"},"b":40.0})");
  CHECK(config_id(Json::parse(R"({"b":40.0,"a":{"y":"z","x":1.5}})")) == "d2199f86");
  CHECK(config_id(Json::parse(R"({"a":2,"b":[1,2]})")) != "33f5506b");
  CHECK(short_count(1000000) == "1e6");
  CHECK(short_count(10000000) == "1e7");
  CHECK(short_count(2500000) == "2.5e6");
  CHECK(short_count(300000) == "3e5");
  CHECK(short_count(20000) == "20000");
  CHECK(short_count(1230000) == "1230000");
}

TEST_CASE("rows sharing an agent name show the config keys that differ, each config listed once under the table") {
  const Json low = Json::parse(R"({"risk_level": 0.1, "actor_lr": 0.0003, "hidden_sizes": [64, 64]})");
  const Json high = Json::parse(R"({"risk_level": 0.5, "actor_lr": 0.0003, "hidden_sizes": [64, 64], "extra": "x"})");
  const Json ppo = Json::parse(R"({"actor_lr": 0.001})");
  std::vector<RunRecord> records;
  for (std::uint64_t seed = 0; seed < 2; ++seed) {
    RunRecord a = hand_made_record("wcsac", "SafetyPointGoal1-v0", seed, 30.0, 10.0);
    a.agent_config = low;
    RunRecord b = hand_made_record("wcsac", "SafetyPointGoal1-v0", seed, 20.0, 10.0);
    b.agent_config = high;
    RunRecord c = hand_made_record("ppo_lag", "SafetyPointGoal1-v0", seed, 10.0, 10.0);
    c.agent_config = ppo;
    RunRecord d = c;
    d.protocol.steps = 2000000;
    d.protocol.eval_every = 1000000;
    d.protocol.num_envs = 16;
    d.metrics.j_r = 5.0;
    RunRecord e = hand_made_record("safe", "SafetyPointGoal1-v0", seed, 1.0, 10.0);
    records.insert(records.end(), {a, b, c, d, e});
  }
  const auto boards = build_leaderboard(records, {});
  REQUIRE(boards.size() == 1);
  REQUIRE(boards[0].rows.size() == 5);
  const std::vector<RowLabel> labels = row_labels(boards[0]);
  const std::string low_id = config_id(low), high_id = config_id(high), ppo_id = config_id(ppo);
  // Ranked by J_r: wcsac low, wcsac high, ppo_lag 1000 steps, ppo_lag 2e6 steps, safe.
  CHECK(labels[0].label == "wcsac " + low_id);
  CHECK(labels[0].differing == std::vector<std::string>{"risk_level=0.1", "extra=unset"});
  CHECK(labels[1].label == "wcsac " + high_id);
  CHECK(labels[1].differing == std::vector<std::string>{"risk_level=0.5", "extra=x"});
  // The same config at two protocols: the steps tell them apart in the label, the other fields are listed.
  CHECK(labels[2].label == "ppo_lag " + ppo_id + " steps=1000");
  CHECK(labels[2].differing == std::vector<std::string>{"envs=1", "eval_every=500"});
  CHECK(labels[3].label == "ppo_lag " + ppo_id + " steps=2e6");
  CHECK(labels[3].differing == std::vector<std::string>{"envs=16", "eval_every=1e6"});
  CHECK(labels[4].label == "safe");
  CHECK(labels[4].config_id.empty());

  const std::string markdown = leaderboard_markdown(boards);
  CHECK_THAT(markdown, Catch::Contains("| wcsac `" + low_id + "` (risk_level=0.1, extra=unset) | 2 | 1000 |"));
  CHECK_THAT(markdown, Catch::Contains("| ppo_lag `" + ppo_id + "` steps=2e6 (envs=16, eval_every=1e6) | 2 | "
                                      "2000000 (16 envs) |"));
  CHECK_THAT(markdown, Catch::Contains("| safe | 2 | 1000 |"));
  CHECK(markdown.find("| wcsac `{") == std::string::npos);  // no config JSON in the table
  const std::string listing = "- `" + ppo_id + "` ppo_lag: `{\"actor_lr\":0.001}`\n";
  REQUIRE(markdown.find(listing) != std::string::npos);
  CHECK(markdown.find(listing, markdown.find(listing) + 1) == std::string::npos);  // once, for both rows
  CHECK_THAT(markdown, Catch::Contains("- `" + low_id + "` wcsac: `" + low.dump() + "`\n"));
  CHECK(markdown.find("Agent configs") > markdown.find("| safe |"));  // under the table

  const Json json = leaderboard_json(boards)["envs"][0];
  CHECK(json["rows"][0]["config_id"] == low_id);
  CHECK(json["rows"][0]["label"] == "wcsac " + low_id);
  CHECK(json["rows"][1]["differing"] == Json{"risk_level=0.5", "extra=x"});
  CHECK(json["rows"][4]["config_id"].is_null());
  REQUIRE(json["configs"].size() == 3);
  CHECK(json["configs"][2]["config_id"] == ppo_id);
  CHECK(json["configs"][2]["agents"] == Json{"ppo_lag"});
  CHECK(json["configs"][2]["config"] == ppo);
}
