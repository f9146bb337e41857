// The smoothing regulariser of SR2L (Shen et al., ICML 2020; spec/baselines.md §7.3) as WCSAC+'s source defines it,
// WCSAC+'s second ingredient: lambda_s * mean_s max_{||s~ - s||_2 <= eps} D(pi(.|s), pi(.|s~)) with the symmetrised
// KL D = (KL(P || Q) + KL(Q || P)) / 2, half of Jeffreys' divergence D_J; it makes the policy change little under
// small observation perturbations. The inner max is projected normalised-gradient ascent (L2 PGD) from a uniform
// start in the ball; the outer gradient flows through both pi(.|s) and pi(.|s~) at the s~ found. The divergence
// is taken between the actor's Gaussians before the tanh squash: the squash is the same bijection at both states, so
// it leaves the KL terms (and D_J) unchanged, and the pre-tanh form has a closed form.
#pragma once

#include <safegym/safegym.h>

#include "baselines/offpolicy/squashed_gaussian_actor.h"

namespace safegym::baselines::offpolicy {

struct SmoothingSettings {
  double epsilon = 0;    // L2 radius of the perturbation (in the observation's own units)
  double weight = 0;     // lambda_s; 0 turns the regulariser off
  int ascent_steps = 0;  // normalised-gradient steps of length 2 eps / ascent_steps after the random start
};

class SmoothingRegularizer {
 public:
  // Throws std::invalid_argument for a negative epsilon, weight or step count.
  explicit SmoothingRegularizer(SmoothingSettings settings);

  bool enabled() const { return settings_.weight > 0; }

  // The adversarial states: s plus a uniform point of the eps-ball, then each ascent step moves s~ by
  // 2 eps / ascent_steps along dD/ds~ / ||dD/ds~|| and projects it back onto the ball. The step lets the ascent cross
  // the whole ball from any start, and the projection keeps s~ in it.
  Matrix<Real> perturbed_observations(const SquashedGaussianActor& actor, const Matrix<Real>& observations,
                                      Rng& rng) const;
  // weight * mean D_J(pi(.|s), pi(.|s~)) / 2 at the given s~; adds its gradient with respect to the actor's parameters
  // (through both states) to `parameter_gradients` if it is set.
  Real penalty(const SquashedGaussianActor& actor, const Matrix<Real>& observations, const Matrix<Real>& perturbed,
               Vector<Real>* parameter_gradients) const;
  // Both: finds s~ and adds the penalty's parameter gradient; returns the penalty.
  Real add_gradient(const SquashedGaussianActor& actor, const Matrix<Real>& observations, Rng& rng,
                    Vector<Real>& parameter_gradients) const;

 private:
  SmoothingSettings settings_;
};

}  // namespace safegym::baselines::offpolicy
