// WCSAC's risk terms (Yang et al. 2021; spec/baselines.md §7.2): the CVaR coefficient k(alpha) that turns a Gaussian
// cost return N(Q_c, V_c) into its worst-case bound Gamma = Q_c + k(alpha) sqrt(V_c), and the per-step threshold d_bar
// that the discounted per-step cost critic is compared with instead of the episodic cost limit d.
#pragma once

namespace safegym::baselines::offpolicy {

// Phi^-1(p), the standard normal quantile, for p in (0, 1): Acklam's rational approximation refined by one Halley
// step on std::erfc, accurate to about 1e-15 relative.
double inverse_normal_cdf(double p);

// k(alpha) = phi(Phi^-1(alpha)) / alpha for the tail fraction alpha in (0, 1]: the CVaR of the worst alpha of a
// standard normal. Smaller alpha is more risk-averse; alpha = 1 gives 0 (WCSAC becomes SAC-Lag). Throws
// std::invalid_argument for alpha outside (0, 1].
double cvar_coefficient(double risk_level);

// d_bar = d (1 - gamma^T) / ((1 - gamma) T) (d / T when gamma = 1): the per-step cost whose discounted sum over an
// episode of T steps is the discounted image of spending d evenly. Throws std::invalid_argument for d < 0, gamma
// outside (0, 1] or T < 1.
double per_step_cost_threshold(double cost_limit, double gamma, int horizon);

}  // namespace safegym::baselines::offpolicy
