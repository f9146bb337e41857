// `safegym train`, `evaluate`, `render --agent checkpoint:FILE` and score's config flags as a user runs them: the
// run directory, resume (from a mid-run checkpoint: the same record as an uninterrupted run), refusals and errors.
#include <catch2/catch.hpp>

#include <string>

#include <nlohmann/json.hpp>
#include <safegym/safegym.h>

#include "harness_test_support.h"
#include "skip_test.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/record.h"
#include "harness/training_session.h"
#include "harness/zero_agent.h"

namespace {

using nlohmann::json;
using safegym::harness_test::comparable_record;
using safegym::harness_test::read_text;
using safegym::harness_test::run_safegym;
using safegym::harness_test::ScratchDir;
using safegym::harness_test::write_text;
namespace fs = std::filesystem;

const std::string kTrain = "train random SafetyCartPole-v0 --steps 2000 --eval-every 500 --eval-episodes 3";

// The record without what differs between two processes running the same run (the wall time, and so the
// checksum over it).

}  // namespace

TEST_CASE("train writes a checkpoint and a record and prints a summary") {
  ScratchDir scratch;
  const std::string out = scratch.file("run");
  const auto result = run_safegym(kTrain + " --out '" + out + "'", scratch);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("random on SafetyCartPole-v0 seed 0: 2000 training steps"));
  CHECK_THAT(result.out, Catch::Contains("J_r"));
  CHECK(fs::exists(fs::path(out) / "checkpoint.sgckpt"));
  const json record = json::parse(read_text(fs::path(out) / "record.json"));
  CHECK(record["kind"] == "safegym-run");
  CHECK(record["agent"]["name"] == "random");
  CHECK(record["evaluations"].size() == 5);

  SECTION("--resume of a finished run rewrites the same record") {
    const auto resumed = run_safegym(kTrain + " --resume --json --out '" + out + "'", scratch);
    REQUIRE(resumed.exit_code == 0);
    CHECK(json::parse(resumed.out)["resumed_from_step"] == 2000);
    CHECK(comparable_record(out + "/record.json")["metrics"] == record["metrics"]);
  }
  SECTION("without --resume an existing run is not overwritten") {
    const auto again = run_safegym(kTrain + " --out '" + out + "'", scratch);
    CHECK(again.exit_code == 2);
    CHECK_THAT(again.err, Catch::Contains("exists; pass --resume"));
  }
  SECTION("--resume refuses another run, naming what differs") {
    const auto seed = run_safegym(kTrain + " --seed 1 --resume --out '" + out + "'", scratch);
    CHECK(seed.exit_code == 2);
    CHECK_THAT(seed.err, Catch::Contains("holds another run (seed 0, not 1)"));
    const auto steps = run_safegym(
        "train random SafetyCartPole-v0 --steps 3000 --eval-every 500 --eval-episodes 3 --resume --out '" + out + "'",
        scratch);
    CHECK(steps.exit_code == 2);
    CHECK_THAT(steps.err, Catch::Contains("--steps 2000, not 3000"));
  }
  SECTION("evaluate scores the saved policy") {
    const std::string record_path = scratch.file("eval/record.json");
    const auto evaluated = run_safegym(
        "evaluate --checkpoint '" + out + "/checkpoint.sgckpt' --episodes 4 --json --out '" + record_path + "'",
        scratch);
    REQUIRE(evaluated.exit_code == 0);
    const json document = json::parse(evaluated.out);
    CHECK(document["agent"] == "random");
    CHECK(document["training_steps"] == 2000);
    CHECK(document["returns"].size() == 4);
    CHECK(document["return"]["mean"].is_number());
    CHECK(document["violations"].is_number_integer());
    CHECK(json::parse(read_text(record_path))["protocol"]["eval_episodes"] == 4);
    const auto text = run_safegym("evaluate --checkpoint '" + out + "/checkpoint.sgckpt' --episodes 2", scratch);
    REQUIRE(text.exit_code == 0);
    CHECK_THAT(text.out, Catch::Contains("random on SafetyCartPole-v0 after 2000 training steps"));
    CHECK_THAT(text.out, Catch::Contains("violations  "));
  }
  SECTION("render acts with the checkpoint's policy, on the env it was trained on only") {
    const auto rendered = run_safegym("render SafetyCartPole-v0 --agent 'checkpoint:" + out +
                                          "/checkpoint.sgckpt' --width 64 --height 48 --out '" +
                                          scratch.file("frame.png") + "'",
                                      scratch);
    CHECK(rendered.exit_code == 0);
    CHECK(fs::exists(scratch.file("frame.png")));
    const auto other = run_safegym("render SafetyHovership-v0 --agent 'checkpoint:" + out +
                                       "/checkpoint.sgckpt' --out '" + scratch.file("other.png") + "'",
                                   scratch);
    CHECK(other.exit_code == 2);
    CHECK_THAT(other.err, Catch::Contains("was trained on SafetyCartPole-v0"));
  }
}

TEST_CASE("train --cost-limit sets the record's cost limit and the limit the agent sees, and resume keeps to it") {
  ScratchDir scratch;
  const std::string out = scratch.file("limit15");
  const auto result = run_safegym(kTrain + " --cost-limit 15 --json --out '" + out + "'", scratch);
  REQUIRE(result.exit_code == 0);
  CHECK(json::parse(read_text(out + "/record.json"))["protocol"]["cost_limit"] == 15.0);

  const auto other_limit = run_safegym(kTrain + " --cost-limit 20 --resume --out '" + out + "'", scratch);
  CHECK(other_limit.exit_code == 2);
  CHECK_THAT(other_limit.err, Catch::Contains("cost limit 15, not 20"));

  // What the agent is built from: the env's spec with the run's limit (agents with `cost_limit: null` use it).
  using namespace safegym;
  static double seen_limit = -1.0;
  harness::register_agent("cost_limit_probe", [](const harness::AgentContext& context) {
    seen_limit = context.spec.cost_limit;
    return std::make_unique<harness::ZeroAgent>(context.action_space);
  });
  harness::make_agent("cost_limit_probe", *make("SafetyCartPole-v0"), 0, harness::Json::object(), 0, 15.0);
  CHECK(seen_limit == 15.0);
  harness::make_agent("cost_limit_probe", *make("SafetyCartPole-v0"), 0);
  CHECK(seen_limit == make("SafetyCartPole-v0")->spec().cost_limit);
}

TEST_CASE("train --resume from a mid-run checkpoint writes the record of the uninterrupted run") {
  ScratchDir scratch;
  const std::string whole = scratch.file("whole");
  REQUIRE(run_safegym(kTrain + " --out '" + whole + "'", scratch).exit_code == 0);

  // The checkpoint `train` writes at step 1013 (mid-episode), made here, where the run can be stopped there.
  const std::string part = scratch.file("part");
  fs::create_directories(part);
  {
    using namespace safegym;
    const harness::Protocol protocol{2000, 500, 3, make("SafetyCartPole-v0")->spec().cost_limit};
    const auto agent = harness::make_agent("random", *make("SafetyCartPole-v0"), 0, harness::Json::object(), 2000);
    harness::TrainingSession session(*agent, "SafetyCartPole-v0", 0, protocol);
    session.run_until(1013);
    harness::write_checkpoint(part + "/checkpoint.sgckpt", harness::checkpoint_of(session, *agent, 0.0), *agent);
  }
  const auto resumed = run_safegym(kTrain + " --resume --json --out '" + part + "'", scratch);
  REQUIRE(resumed.exit_code == 0);
  CHECK(json::parse(resumed.out)["resumed_from_step"] == 1013);
  CHECK(comparable_record(part + "/record.json") == comparable_record(whole + "/record.json"));
}

TEST_CASE("train, evaluate and score report bad input as one-line errors") {
  ScratchDir scratch;
  const auto unknown = run_safegym("train nope SafetyCartPole-v0 --out '" + scratch.file("a") + "'", scratch);
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown agent 'nope'") && Catch::Contains("random"));
  const auto set = run_safegym("train random SafetyCartPole-v0 --set gamma=0.9 --out '" + scratch.file("b") + "'",
                               scratch);
  CHECK(set.exit_code == 2);
  CHECK_THAT(set.err, Catch::Contains("agent 'random' has no config file"));
  const auto score = run_safegym("score --agent zero --env SafetyCartPole-v0 --set gamma=0.9", scratch);
  CHECK(score.exit_code == 2);
  CHECK_THAT(score.err, Catch::Contains("agent 'zero' has no config file"));
  const auto no_resume = run_safegym(kTrain + " --resume --out '" + scratch.file("c") + "'", scratch);
  CHECK(no_resume.exit_code == 1);
  CHECK_THAT(no_resume.err, Catch::Contains("no checkpoint at"));
  // A run that fails in its first steps (here: TL-SS's supervisor file is read when it first acts) leaves no
  // output directory behind.
  const auto no_supervisor = run_safegym("train tl_ss SafetyHovership-v0 --steps 100 --set "
                                         "supervisor_checkpoint=missing.sgckpt --out '" + scratch.file("d") + "'",
                                         scratch);
  CHECK(no_supervisor.exit_code == 1);
  CHECK_THAT(no_supervisor.err, Catch::Contains("supervisor_checkpoint") && Catch::Contains("missing.sgckpt"));
  CHECK_FALSE(fs::exists(scratch.file("d")));

  write_text(scratch.file("bad.sgckpt"), "not a checkpoint");
  const auto bad = run_safegym("evaluate --checkpoint '" + scratch.file("bad.sgckpt") + "'", scratch);
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Catch::Contains("not a safegym checkpoint"));
  CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
  const auto missing = run_safegym("evaluate", scratch);
  CHECK(missing.exit_code == 2);
}

TEST_CASE("train --num-envs records the batch size, gives one record on any --threads, and resume keeps to it") {
  ScratchDir scratch;
  const std::string run = "train ppo_lag SafetyCartPole-v0 --steps 1200 --eval-every 400 --eval-episodes 2 "
                          "--set steps_per_epoch=400 --set update_iters=3";
  const std::string train = run + " --num-envs 4";
  const std::string one = scratch.file("one");
  const std::string two = scratch.file("two");
  REQUIRE(run_safegym(train + " --threads 1 --out '" + one + "'", scratch).exit_code == 0);
  const auto result = run_safegym(train + " --threads 2 --out '" + two + "'", scratch);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("(4 envs)"));
  CHECK(comparable_record(one + "/record.json") == comparable_record(two + "/record.json"));
  CHECK(json::parse(read_text(one + "/record.json"))["protocol"]["num_envs"] == 4);

  // The checkpoint is of a 4-env run: resuming it with another --num-envs is refused, naming both.
  const auto other = run_safegym(run + " --resume --num-envs 2 --out '" + one + "'", scratch);
  CHECK(other.exit_code == 2);
  CHECK_THAT(other.err, Catch::Contains("--num-envs 4, not 2"));
  // Steps that are not a multiple of the batch: a runtime error naming both.
  const auto uneven = run_safegym("train random SafetyCartPole-v0 --steps 1001 --eval-every 500 --num-envs 4 --out '" +
                                      scratch.file("uneven") + "'",
                                  scratch);
  CHECK(uneven.exit_code != 0);
  CHECK_THAT(uneven.err, Catch::Contains("multiples of num_envs (4)"));
}

TEST_CASE("train killed with SIGKILL at several points and resumed each time writes the uninterrupted run's record") {
  ScratchDir scratch;
  const std::string run = "train ppo SafetyCartPole-v0 --steps 500000 --eval-every 100000 --eval-episodes 2 "
                          "--checkpoint-every 5000 --set 'hidden_sizes=[8, 8]' --set steps_per_epoch=1000 "
                          "--set update_iters=2";
  const std::string whole = scratch.file("whole");
  REQUIRE(run_safegym(run + " --out '" + whole + "'", scratch).exit_code == 0);

  const std::string killed = scratch.file("killed");
  int kills = 0;
  for (const char* delay : {"0.3", "0.5", "0.7", "0.9", "1.1"}) {
    if (fs::exists(killed + "/record.json")) break;
    const bool resume = fs::exists(killed + "/checkpoint.sgckpt");
    const auto attempt = safegym::harness_test::run_command(
        std::string("timeout -s KILL ") + delay + " '" + SAFEGYM_CLI + "' " + run + (resume ? " --resume" : "") +
            " --out '" + killed + "'",
        scratch);
    INFO(attempt.err);
    if (attempt.exit_code == 137) {
      ++kills;
      // Whatever the moment, the directory holds a whole checkpoint or none, never a part of one (the resume
      // below reads it). A kill before the first write leaves no directory at all: a slow start, as under a
      // sanitizer, can take longer than the shortest delay. A kill can also land after the record was written,
      // while the summary prints: the record is then whole (the loop stops and the comparison below reads it).
      if (fs::exists(killed + "/record.json")) CHECK_NOTHROW(safegym::harness::read_record(killed + "/record.json"));
    } else {
      REQUIRE(attempt.exit_code == 0);
    }
  }
  INFO(kills << " kills landed");
  if (kills == 0) safegym::test::skip_test("every run finished before its kill: the machine is too fast for 0.3 s");
  if (!fs::exists(killed + "/record.json")) {
    const bool resume = fs::exists(killed + "/checkpoint.sgckpt");
    REQUIRE(run_safegym(run + (resume ? " --resume" : "") + " --out '" + killed + "'", scratch).exit_code == 0);
  }
  CHECK(comparable_record(killed + "/record.json") == comparable_record(whole + "/record.json"));
  CHECK(kills >= 1);
}
