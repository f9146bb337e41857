// Shared by the checkpoint and training tests: a short protocol, an agent's saved state as bytes to compare, and the
// check that a run resumed from a checkpoint equals the uninterrupted run.
#pragma once

#include <catch2/catch.hpp>

#include <functional>
#include <memory>
#include <sstream>
#include <string>

#include "harness_test_support.h"
#include "harness/agent.h"
#include "harness/checkpoint.h"
#include "harness/run_loop.h"
#include "harness/state_stream.h"
#include "harness/training_session.h"

namespace safegym::checkpoint_test {

// 3000 steps, an evaluation every 1000 on 3 episodes (cost limit 25).
inline harness::Protocol short_protocol() { return harness::Protocol{3000, 1000, 3, 25.0}; }

inline std::string saved_state(const harness::Agent& agent) {
  std::ostringstream bytes(std::ios::binary);
  harness::StateWriter out(bytes);
  agent.save(out);
  return bytes.str();
}

// Trains one agent from `make_agent` through `protocol` uninterrupted and another that stops at the first step at or
// after `stop` that lies inside an episode, is checkpointed to a file and resumed from it; both must end with the
// same run log and the same saved state.
inline void check_resume_equals_uninterrupted(const std::function<std::unique_ptr<harness::Agent>()>& make_agent,
                                              const std::string& env_id, std::uint64_t seed,
                                              const harness::Protocol& protocol, long long stop) {
  const auto uninterrupted_agent = make_agent();
  const harness::RunLog uninterrupted = harness::run_protocol(*uninterrupted_agent, env_id, seed, protocol);

  harness_test::ScratchDir scratch;
  const std::string path = scratch.file("run.sgckpt");
  {
    const auto agent = make_agent();
    harness::TrainingSession first(*agent, env_id, seed, protocol);
    first.run_until(stop);
    while (first.state().episodes.front().log.length == 0) first.run_until(++stop);
    harness::write_checkpoint(path, harness::checkpoint_of(first, *agent, 0.0), *agent);
  }
  harness::LoadedCheckpoint loaded = harness::read_checkpoint(path);
  harness::TrainingSession resumed(*loaded.agent, env_id, seed, protocol, std::move(loaded.checkpoint.training));
  resumed.run_until(protocol.steps);
  CHECK(resumed.log() == uninterrupted);
  CHECK(saved_state(*loaded.agent) == saved_state(*uninterrupted_agent));
}

}  // namespace safegym::checkpoint_test
