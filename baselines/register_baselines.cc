#include "baselines/register_baselines.h"

#include <mutex>

#include "leaderboard/agent_registry.h"

namespace safegym::baselines {

void register_baseline_agents() {
  static std::once_flag registered;
  std::call_once(registered, [] {});
}

}  // namespace safegym::baselines
