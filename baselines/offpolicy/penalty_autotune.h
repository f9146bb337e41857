// SAC-PA's failure penalty p (spec/baselines.md §8): the critics learn reward - p * c with c the failure indicator,
// and p follows min_p max_pi through the loss L(p) = -p * mean(c over the batch), i.e. a gradient step
// p <- p + lr * mean(c). p never falls: the safe value function theory (Massiani et al.) says every p above a
// threshold p* makes the penalised optimum safe, and a larger one does not hurt it.
#pragma once

#include "baselines/nn/eigen_types.h"
#include "harness/state_archive.h"

namespace safegym::baselines::offpolicy {

class PenaltyAutotune {
 public:
  PenaltyAutotune(double initial, double learning_rate);

  double value() const { return penalty_; }
  // One step from a batch's failure indicators.
  void update(const nn::RowVector<nn::Real>& failures);

  void serialize(harness::StateArchive& archive);

 private:
  double penalty_;
  double learning_rate_;
};

}  // namespace safegym::baselines::offpolicy
