#include "harness/agent.h"

namespace safegym::harness {

void Agent::observe(const Transition& transition) {
  const std::uint8_t terminated = transition.terminated ? 1 : 0;
  const std::uint8_t truncated = transition.truncated ? 1 : 0;
  observe_batch(TransitionBatch{1, transition.obs, transition.action, {&transition.reward, 1}, {&transition.cost, 1},
                                {&terminated, 1}, {&truncated, 1}, transition.next_obs});
}

}  // namespace safegym::harness
