#include "leaderboard/fixed_policy_agent.h"

#include <fstream>
#include <stdexcept>

#include "leaderboard/atomic_file.h"

namespace safegym::harness {

void FixedPolicyAgent::save(const std::string& path) const {
  write_file_atomically(path, Json{{"agent", name()}, {"config", config()}}.dump(2) + "\n");
}

void FixedPolicyAgent::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const Json saved = Json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (saved != Json{{"agent", name()}, {"config", config()}}) {
    throw std::runtime_error(path + ": not a saved '" + name() + "' agent with config " + config().dump());
  }
}

}  // namespace safegym::harness
