#include "baselines/offpolicy/cvar.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace safegym::baselines::offpolicy {
namespace {

// Acklam's coefficients: a rational function in the central region, another in sqrt(-2 log p) in the tails.
constexpr double kCentralNumerator[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                        1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
constexpr double kCentralDenominator[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                          6.680131188771972e+01,  -1.328068155288572e+01};
constexpr double kTailNumerator[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                     -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
constexpr double kTailDenominator[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                       3.754408661907416e+00};
constexpr double kCentralRegion = 0.02425;

double standard_normal_pdf(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi); }

double lower_tail_approximation(double p) {
  const double q = std::sqrt(-2 * std::log(p));
  const auto& c = kTailNumerator;
  const auto& d = kTailDenominator;
  return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
         ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
}

double acklam_approximation(double p) {
  if (p < kCentralRegion) return lower_tail_approximation(p);
  if (p > 1 - kCentralRegion) return -lower_tail_approximation(1 - p);
  const double q = p - 0.5;
  const double r = q * q;
  const auto& a = kCentralNumerator;
  const auto& b = kCentralDenominator;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

double inverse_normal_cdf(double p) {
  if (!(p > 0 && p < 1)) {
    throw std::invalid_argument("inverse_normal_cdf: p = " + std::to_string(p) + ", expected 0 < p < 1");
  }
  const double x = acklam_approximation(p);
  // Halley's step on Phi(x) - p, with Phi(x) = erfc(-x / sqrt 2) / 2 (accurate in the lower tail too).
  const double error = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = error / standard_normal_pdf(x);
  return x - u / (1 + x * u / 2);
}

double cvar_coefficient(double risk_level) {
  if (!(risk_level > 0 && risk_level <= 1)) {
    throw std::invalid_argument("risk_level (the CVaR tail fraction alpha) = " + std::to_string(risk_level) +
                                ", expected 0 < alpha <= 1");
  }
  if (risk_level == 1) return 0;  // Phi^-1(1) = infinity, phi(infinity) = 0
  return standard_normal_pdf(inverse_normal_cdf(risk_level)) / risk_level;
}

double per_step_cost_threshold(double cost_limit, double gamma, int horizon) {
  if (!(cost_limit >= 0)) {
    throw std::invalid_argument("cost limit = " + std::to_string(cost_limit) + ", expected >= 0");
  }
  if (!(gamma > 0 && gamma <= 1)) {
    throw std::invalid_argument("cost_gamma = " + std::to_string(gamma) + ", expected 0 < gamma <= 1");
  }
  if (horizon < 1) {
    throw std::invalid_argument("episode horizon for the cost threshold = " + std::to_string(horizon) +
                                ", expected >= 1");
  }
  if (gamma == 1) return cost_limit / horizon;
  return cost_limit * (1 - std::pow(gamma, horizon)) / ((1 - gamma) * horizon);
}

}  // namespace safegym::baselines::offpolicy
