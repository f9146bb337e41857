// Resume determinism: a run stopped at a checkpoint (at an episode boundary or in the middle of an episode) and
// continued from the file gives the same log, agent state and record, bit for bit, as the uninterrupted run.
#include <catch2/catch.hpp>

#include <string>

#include <safegym/safegym.h>

#include "checkpoint_test_support.h"
#include "harness_test_support.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/record.h"
#include "harness/training_session.h"

namespace {

using namespace safegym;
using safegym::checkpoint_test::saved_state;
using safegym::checkpoint_test::short_protocol;
using safegym::harness_test::ScratchDir;

constexpr std::uint64_t kSeed = 3;

std::unique_ptr<harness::Agent> random_agent(const std::string& id) {
  return harness::make_agent("random", *make(id), kSeed, harness::Json::object(), short_protocol().steps);
}

// The record of the run, with the wall time fixed at 0 (the one thing that may differ).
harness::Json record_of(const harness::Agent& agent, const std::string& id, const harness::RunLog& log) {
  return harness::record_json(harness::make_record(agent, make(id)->spec(), kSeed, short_protocol(), log, 0.0));
}

}  // namespace

TEST_CASE("training episodes are reset with seeds derived from the run seed and the episode index") {
  CHECK(harness::training_episode_seed(0, 0) != harness::training_episode_seed(0, 1));
  CHECK(harness::training_episode_seed(0, 0) != harness::training_episode_seed(1, 0));
  CHECK(harness::training_episode_seed(5, 12) == harness::training_episode_seed(5, 12));
}

TEST_CASE("a run resumed from a checkpoint equals the uninterrupted run bit for bit") {
  const std::string id = GENERATE(as<std::string>{}, "SafetyCartPole-v0", "SafetyHovership-v0");
  const auto uninterrupted_agent = random_agent(id);
  const harness::RunLog uninterrupted = harness::run_protocol(*uninterrupted_agent, id, kSeed, short_protocol());
  REQUIRE(uninterrupted.training_steps == 3000);

  // Half way, and a step inside an episode (checked: the unfinished episode has steps to replay).
  for (const long long stop : {1500LL, 1537LL}) {
    DYNAMIC_SECTION(id << " stopped at step " << stop) {
      ScratchDir scratch;
      const std::string path = scratch.file("run.sgckpt");
      {
        const auto agent = random_agent(id);
        harness::TrainingSession first(*agent, id, kSeed, short_protocol());
        first.run_until(stop);
        if (stop == 1537) REQUIRE(first.state().episodes.front().log.length > 0);
        harness::write_checkpoint(path, harness::checkpoint_of(first, *agent, 0.0), *agent);
      }
      harness::LoadedCheckpoint loaded = harness::read_checkpoint(path);
      harness::TrainingSession resumed(*loaded.agent, id, kSeed, short_protocol(),
                                       std::move(loaded.checkpoint.training));
      resumed.run_until(short_protocol().steps);
      CHECK(resumed.finished());
      CHECK(resumed.log() == uninterrupted);
      CHECK(saved_state(*loaded.agent) == saved_state(*uninterrupted_agent));
      CHECK(record_of(*loaded.agent, id, resumed.log()) ==
            record_of(*uninterrupted_agent, id, uninterrupted));
    }
  }
}

TEST_CASE("a checkpoint whose unfinished episode does not replay to its saved observation is refused") {
  const std::string id = "SafetyCartPole-v0";
  const auto agent = random_agent(id);
  harness::TrainingSession session(*agent, id, kSeed, short_protocol());
  session.run_until(7);
  harness::TrainingState state = session.state();
  REQUIRE(state.episodes.front().running);
  state.episodes.front().last_obs.front() += 1e-9;
  CHECK_THROWS_WITH(harness::TrainingSession(*agent, id, kSeed, short_protocol(), state),
                    Catch::Contains("does not reach the saved observation"));
}
