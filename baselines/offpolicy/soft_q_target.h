// SAC's critic target for a batch: y = r + gamma (1 - done) (min(Q1'(s', a'), Q2'(s', a')) - alpha log pi(a'|s')),
// a' ~ pi(.|s') and Q' the target networks. A pure function, so the target is tested on hand-made numbers.
#pragma once

#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::offpolicy {

inline nn::RowVector<nn::Real> soft_q_target(const nn::RowVector<nn::Real>& rewards,
                                             const nn::RowVector<nn::Real>& terminals,
                                             const nn::RowVector<nn::Real>& next_q1,
                                             const nn::RowVector<nn::Real>& next_q2,
                                             const nn::RowVector<nn::Real>& next_log_probs, nn::Real gamma,
                                             nn::Real alpha) {
  const auto soft_value = next_q1.array().min(next_q2.array()) - alpha * next_log_probs.array();
  return (rewards.array() + gamma * (nn::Real(1) - terminals.array()) * soft_value).matrix();
}

}  // namespace safegym::baselines::offpolicy
