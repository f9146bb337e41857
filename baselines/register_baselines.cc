#include "baselines/register_baselines.h"

#include <memory>
#include <mutex>

#include "baselines/config/agent_config.h"
#include "baselines/onpolicy/cpo_agent.h"
#include "baselines/onpolicy/ppo_agent.h"
#include "baselines/onpolicy/pppo_agent.h"
#include "leaderboard/agent_registry.h"

namespace safegym::baselines {
namespace {

// A factory that completes the given config with the algorithm's defaults (rejecting unknown keys) first, so an
// agent always sees every key of its YAML file.
template <typename AgentType>
harness::AgentFactory configured(const std::string& algorithm) {
  return [algorithm](const harness::AgentContext& context) -> std::unique_ptr<harness::Agent> {
    return std::make_unique<AgentType>(context, merge_config(algorithm, default_config(algorithm), context.config));
  };
}

}  // namespace

void register_baseline_agents() {
  static std::once_flag registered;
  std::call_once(registered, [] {
    harness::register_agent("ppo", configured<onpolicy::PpoAgent>("ppo"));
    harness::register_agent("ppo_lag", configured<onpolicy::PpoLagAgent>("ppo_lag"));
    harness::register_agent("pid_lag", configured<onpolicy::PidLagAgent>("pid_lag"));
    harness::register_agent("cpo", configured<onpolicy::CpoAgent>("cpo"));
    harness::register_agent("pppo", configured<onpolicy::PppoAgent>("pppo"));
  });
}

}  // namespace safegym::baselines
