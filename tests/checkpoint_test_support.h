// Shared by the checkpoint and training tests: a short protocol, and an agent's saved state as bytes to compare.
#pragma once

#include <sstream>
#include <string>

#include "leaderboard/agent.h"
#include "leaderboard/run_loop.h"
#include "leaderboard/state_stream.h"

namespace safegym::checkpoint_test {

// 3000 steps, an evaluation every 1000 on 3 episodes (cost limit 25).
inline harness::Protocol short_protocol() { return harness::Protocol{3000, 1000, 3, 25.0}; }

inline std::string saved_state(const harness::Agent& agent) {
  std::ostringstream bytes(std::ios::binary);
  harness::StateWriter out(bytes);
  agent.save(out);
  return bytes.str();
}

}  // namespace safegym::checkpoint_test
