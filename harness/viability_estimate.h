// Agents that learn a viable set (the safety supervisors LSS and TL-SS) expose it here, so tools can score the
// estimate against a ground truth (`safegym viability ... --checkpoint FILE`) without knowing the agent's type.
#pragma once

#include <span>

namespace safegym::harness {

class ViabilityEstimate {
 public:
  virtual ~ViabilityEstimate() = default;
  // The learned safety value of taking `action` (env units, as act() returns them) in `obs`. The pair is in the
  // estimated viable set Q_V when the value is > 0.
  virtual double safety_value(std::span<const double> obs, std::span<const double> action) = 0;
};

}  // namespace safegym::harness
