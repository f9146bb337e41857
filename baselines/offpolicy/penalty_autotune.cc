#include "baselines/offpolicy/penalty_autotune.h"

#include <stdexcept>
#include <string>

namespace safegym::baselines::offpolicy {

PenaltyAutotune::PenaltyAutotune(double initial, double learning_rate)
    : penalty_(initial), learning_rate_(learning_rate) {
  if (initial < 0 || learning_rate < 0) {
    throw std::invalid_argument("penalty autotune: penalty_init and penalty_lr must be >= 0, got " +
                                std::to_string(initial) + " and " + std::to_string(learning_rate));
  }
}

void PenaltyAutotune::update(const nn::RowVector<nn::Real>& failures) {
  // dL/dp = -mean(c): descending L raises p by lr * mean(c).
  penalty_ += learning_rate_ * static_cast<double>(failures.mean());
}

void PenaltyAutotune::serialize(harness::StateArchive& archive) {
  archive.section("penalty_autotune");
  archive.f64(penalty_);
}

}  // namespace safegym::baselines::offpolicy
