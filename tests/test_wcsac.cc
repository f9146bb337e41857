// WCSAC and WCSAC+ (spec/baselines.md §7.2-7.4): the CVaR coefficient and per-step threshold against the spec's
// numbers, the cost critics' targets on a batch worked by hand, the variance loss, Jeffreys divergence and the
// smoothing regulariser against Monte Carlo and finite differences, the safety weight's direction, and short runs on
// SafetyHovership-v0 that train and resume from a checkpoint exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <safegym/safegym.h>

#include "baselines/offpolicy/cvar.h"
#include "baselines/offpolicy/jeffreys_divergence.h"
#include "baselines/offpolicy/safety_critic_targets.h"
#include "baselines/offpolicy/safety_weight.h"
#include "baselines/offpolicy/smoothing_regularizer.h"
#include "baselines/offpolicy/wcsac_agent.h"
#include "baselines/config/agent_config.h"
#include "baselines/register_baselines.h"
#include "checkpoint_test_support.h"
#include "harness_test_support.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/run_loop.h"
#include "harness/training_session.h"
#include "nn_test_support.h"

namespace {

using namespace safegym;
using namespace safegym::baselines::offpolicy;
namespace nn = safegym::baselines::nn;
using harness::Json;
using nn_test::finite_difference_gradient;
using nn_test::random_matrix;
using nn_test::relative_error;

RowVector<double> row(std::initializer_list<double> values) {
  RowVector<double> result(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double value : values) result[i++] = value;
  return result;
}

// log N(x; mean, exp(log_std)^2) of a diagonal Gaussian, summed over coordinates.
double log_density(const Vector<double>& x, const Vector<double>& mean, const Vector<double>& log_std) {
  const Vector<double> z = ((x - mean).array() / log_std.array().exp()).matrix();
  return -0.5 * z.squaredNorm() - log_std.sum() - 0.5 * static_cast<double>(x.size()) * std::log(2 * M_PI);
}

// A Monte Carlo estimate of E_P[log p - log q] and its standard error, P and Q diagonal Gaussians.
std::pair<double, double> monte_carlo_kl(const Vector<double>& mean_p, const Vector<double>& log_std_p,
                                         const Vector<double>& mean_q, const Vector<double>& log_std_q, int samples,
                                         Rng& rng) {
  double sum = 0;
  double square_sum = 0;
  Vector<double> x(mean_p.size());
  for (int n = 0; n < samples; ++n) {
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = mean_p[i] + std::exp(log_std_p[i]) * rng.normal();
    const double log_ratio = log_density(x, mean_p, log_std_p) - log_density(x, mean_q, log_std_q);
    sum += log_ratio;
    square_sum += log_ratio * log_ratio;
  }
  const double mean = sum / samples;
  const double variance = square_sum / samples - mean * mean;
  return {mean, std::sqrt(variance / samples)};
}

// A 3-state, 2-action tanh actor with weights of order 1: the initialisation's 0.01 output gain would make the
// policy nearly the same at every state, and its divergences too small to difference in single precision.
SquashedGaussianActor varied_actor(const std::vector<int>& hidden_sizes, Rng& rng) {
  SquashedGaussianActor actor(3, 2, hidden_sizes, nn::Activation::Tanh, rng);
  actor.parameters().values = nn_test::random_vector(actor.parameters().size(), rng, 0.5).cast<Real>();
  return actor;
}

// Small networks and a short schedule: a few thousand steps make hundreds of gradient steps in seconds.
Json quick_config() {
  return {{"hidden_sizes", {16, 16}}, {"batch_size", 32},    {"replay_size", 5000},   {"start_steps", 200},
          {"update_after", 200},      {"update_every", 10},  {"steps_per_epoch", 500}, {"cost_limit", 5.0}};
}

std::unique_ptr<harness::Agent> make_quick_agent(const std::string& algorithm, const Env& env, std::uint64_t seed,
                                                 long long budget = 0) {
  baselines::register_baseline_agents();
  return harness::make_agent(algorithm, env, seed, quick_config(), budget);
}

// WCSAC with its actor hook opened for a gradient check.
class ExposedWcsac : public WcsacAgent {
 public:
  using WcsacAgent::add_actor_safety_gradient;
  using WcsacAgent::WcsacAgent;
};

}  // namespace

TEST_CASE("k(alpha) = phi(Phi^-1(alpha)) / alpha matches the spec's values and vanishes at alpha = 1") {
  CHECK(cvar_coefficient(0.1) == Approx(1.755).margin(5e-4));
  CHECK(cvar_coefficient(0.25) == Approx(1.271).margin(5e-4));
  CHECK(cvar_coefficient(0.5) == Approx(0.798).margin(5e-4));
  CHECK(cvar_coefficient(0.9) == Approx(0.195).margin(5e-4));
  CHECK(cvar_coefficient(1.0) == 0.0);
  CHECK(cvar_coefficient(0.5) == Approx(2 / std::sqrt(2 * M_PI)).epsilon(1e-14));
  for (const double bad : {0.0, -0.1, 1.5}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(cvar_coefficient(bad), Catch::Contains("risk_level") && Catch::Contains("0 < alpha <= 1"));
  }
}

TEST_CASE("The inverse normal cdf inverts Phi to near machine precision, tails included") {
  for (const double p : {1e-12, 1e-6, 0.01, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.97575, 0.999, 1 - 1e-9}) {
    CAPTURE(p);
    const double x = inverse_normal_cdf(p);
    CHECK(0.5 * std::erfc(-x / std::sqrt(2.0)) == Approx(p).epsilon(1e-12));
  }
  CHECK(inverse_normal_cdf(0.5) == Approx(0.0).margin(1e-15));
  CHECK(inverse_normal_cdf(0.975) == Approx(1.959963984540054).epsilon(1e-14));
  CHECK_THROWS_WITH(inverse_normal_cdf(1.0), Catch::Contains("expected 0 < p < 1"));
}

TEST_CASE("The per-step cost threshold of d 15 over 1000 steps at gamma 0.99 is about 1.50") {
  CHECK(per_step_cost_threshold(15, 0.99, 1000) == Approx(1.50).margin(1e-3));
  CHECK(per_step_cost_threshold(25, 0.99, 1000) == Approx(2.50).margin(1e-3));
  CHECK(per_step_cost_threshold(10, 1.0, 100) == Approx(0.1));
  CHECK(per_step_cost_threshold(3, 0.5, 1) == Approx(3.0));  // one step: the limit itself
  CHECK_THROWS_WITH(per_step_cost_threshold(15, 0.99, 0), Catch::Contains("horizon") && Catch::Contains(">= 1"));
  CHECK_THROWS_WITH(per_step_cost_threshold(15, 1.5, 10), Catch::Contains("cost_gamma"));
}

TEST_CASE("The cost mean and variance targets on a hand-made batch, the terminal one without a future") {
  // Transition 0: c 1, Q_c' 2, V_c' 0.5, Q_c 2.5; 1: c 0, Q_c' 1, V_c' 2, Q_c 0.5; 2 (terminal): c 1, Q_c' 3, V_c' 4,
  // Q_c 0.5. gamma 0.9.
  const RowVector<double> costs = row({1, 0, 1});
  const RowVector<double> terminals = row({0, 0, 1});
  const RowVector<double> next_mean = row({2, 1, 3});
  const RowVector<double> next_variance = row({0.5, 2, 4});
  const RowVector<double> current_mean = row({2.5, 0.5, 0.5});
  const double gamma = 0.9;

  // c + gamma (1 - done) Q_c': 1 + 0.9 * 2, 0 + 0.9 * 1, 1.
  const RowVector<double> mean_target = cost_mean_target(costs, terminals, next_mean, gamma);
  CHECK(relative_error(mean_target, row({2.8, 0.9, 1.0})) < 1e-15);

  // c^2 + 2 gamma c Q_c' + gamma^2 V_c' + gamma^2 Q_c'^2 - Q_c^2:
  //   1 + 3.6 + 0.405 + 3.24 - 6.25 = 1.995;  0 + 0 + 1.62 + 0.81 - 0.25 = 2.18;  terminal: 1 - 0.25 = 0.75.
  const RowVector<double> variance_target =
      cost_variance_target(costs, terminals, next_mean, next_variance, current_mean, gamma);
  CHECK(relative_error(variance_target, row({1.995, 2.18, 0.75})) < 1e-14);

  // A negative estimate (c 0 at a terminal state, Q_c 1) is clipped to 1e-8.
  const RowVector<double> clipped = cost_variance_target(row({0}), row({1}), row({5}), row({5}), row({1}), gamma);
  CHECK(clipped[0] == Approx(1e-8));
}

TEST_CASE("The variance loss 0.5 mean(V + V_t - 2 sqrt(V V_t)) has the gradient finite differences give") {
  const RowVector<double> target = row({0.3, 1.2, 4.0, 0.01});
  const RowVector<double> variance = row({0.5, 1.2, 2.0, 0.2});
  const VarianceLoss<double> loss = variance_loss(variance, target);
  // Hand: 0.5 / 4 * sum (sqrt V - sqrt V_t)^2.
  CHECK(loss.value == Approx(0.125 * (variance.array().sqrt() - target.array().sqrt()).square().sum()));
  CHECK(loss.gradient[1] == Approx(0.0).margin(1e-15));  // at V = V_t
  const auto f = [&](const Vector<double>& v) { return variance_loss<double>(v.transpose(), target).value; };
  CHECK(relative_error(loss.gradient.transpose(), finite_difference_gradient(f, variance.transpose())) < 1e-8);
}

TEST_CASE("Jeffreys divergence between diagonal Gaussians equals a Monte Carlo estimate of KL(P||Q) + KL(Q||P)") {
  Vector<double> mean_p(3), log_std_p(3), mean_q(3), log_std_q(3);
  mean_p << 0.2, -0.5, 1.0;
  log_std_p << 0.0, -0.3, 0.4;
  mean_q << -0.1, 0.3, 1.2;
  log_std_q << 0.2, 0.1, 0.0;
  const JeffreysDivergence<double> closed = jeffreys_divergence<double>(mean_p, log_std_p, mean_q, log_std_q);
  Rng rng(11);
  constexpr int kSamples = 400000;
  const auto [forward, forward_error] = monte_carlo_kl(mean_p, log_std_p, mean_q, log_std_q, kSamples, rng);
  const auto [backward, backward_error] = monte_carlo_kl(mean_q, log_std_q, mean_p, log_std_p, kSamples, rng);
  const double standard_error = std::hypot(forward_error, backward_error);
  CAPTURE(closed.values[0], forward + backward, standard_error);
  CHECK(std::abs(closed.values[0] - (forward + backward)) < 5 * standard_error);
  CHECK(standard_error < 0.01 * closed.values[0]);  // the check above is a sharp one

  const JeffreysDivergence<double> same = jeffreys_divergence<double>(mean_p, log_std_p, mean_p, log_std_p);
  CHECK(same.values[0] == Approx(0.0).margin(1e-15));
}

TEST_CASE("Jeffreys divergence's gradients with respect to both means and log stds match finite differences") {
  Rng rng(12);
  const Matrix<double> mean_1 = random_matrix(2, 4, rng);
  const Matrix<double> log_std_1 = random_matrix(2, 4, rng, 0.5);
  const Matrix<double> mean_2 = random_matrix(2, 4, rng);
  const Matrix<double> log_std_2 = random_matrix(2, 4, rng, 0.5);
  const JeffreysDivergence<double> divergence = jeffreys_divergence(mean_1, log_std_1, mean_2, log_std_2);
  // The sum over columns as a function of one argument at a time, flattened.
  const auto check_gradient = [&](int argument, const Matrix<double>& analytic) {
    const auto f = [&](const Vector<double>& flat) {
      Matrix<double> arguments[] = {mean_1, log_std_1, mean_2, log_std_2};
      arguments[argument] = Eigen::Map<const Matrix<double>>(flat.data(), 2, 4);
      return jeffreys_divergence(arguments[0], arguments[1], arguments[2], arguments[3]).values.sum();
    };
    const Matrix<double>* points[] = {&mean_1, &log_std_1, &mean_2, &log_std_2};
    const Vector<double> at = Eigen::Map<const Vector<double>>(points[argument]->data(), 8);
    const Vector<double> flat_analytic = Eigen::Map<const Vector<double>>(analytic.data(), 8);
    CAPTURE(argument);
    CHECK(relative_error(flat_analytic, finite_difference_gradient(f, at)) < 1e-8);
  };
  check_gradient(0, divergence.mean_1_gradient);
  check_gradient(1, divergence.log_std_1_gradient);
  check_gradient(2, divergence.mean_2_gradient);
  check_gradient(3, divergence.log_std_2_gradient);
  CHECK_THROWS_WITH(jeffreys_divergence<double>(mean_1, log_std_1, mean_2.leftCols(3), log_std_2),
                    Catch::Contains("2x3") && Catch::Contains("2x4"));
}

TEST_CASE("The smoothing penalty's actor gradient matches finite differences at a fixed perturbed state") {
  Rng rng(13);
  const SquashedGaussianActor actor = varied_actor({8}, rng);
  const SmoothingRegularizer regularizer({.epsilon = 0.3, .weight = 2.0, .ascent_steps = 3});
  const Matrix<Real> observations = random_matrix(3, 5, rng).cast<Real>();
  const Matrix<Real> perturbed = observations + random_matrix(3, 5, rng, 0.5).cast<Real>();

  Vector<Real> analytic = Vector<Real>::Zero(actor.parameters().size());
  const Real penalty = regularizer.penalty(actor, observations, perturbed, &analytic);
  CHECK(penalty > 0);
  // The symmetrised KL, half of Jeffreys' divergence (WCSAC+'s source), times the weight 2, averaged over states.
  Matrix<Real> clean_mean, clean_log_std, shifted_mean, shifted_log_std;
  nn::Mlp<Real>::Cache cache;
  actor.distribution(observations, cache, clean_mean, clean_log_std);
  actor.distribution(perturbed, cache, shifted_mean, shifted_log_std);
  const Real jeffreys = jeffreys_divergence(clean_mean, clean_log_std, shifted_mean, shifted_log_std).values.mean();
  CHECK(penalty == Approx(2.0 * 0.5 * jeffreys).epsilon(1e-5));
  // Single precision: a wide step and a loose tolerance.
  SquashedGaussianActor probe = actor;
  const auto f = [&](const Vector<double>& values) {
    probe.parameters().values = values.cast<Real>();
    return static_cast<double>(regularizer.penalty(probe, observations, perturbed, nullptr));
  };
  const Vector<double> numeric = finite_difference_gradient(f, actor.parameters().values.cast<double>(), 1e-2);
  CHECK(relative_error(analytic.cast<double>(), numeric) < 2e-3);
}

TEST_CASE("The smoothing regulariser's adversarial states stay in the L2 eps-ball and diverge more than random ones") {
  Rng rng(14);
  const SquashedGaussianActor actor = varied_actor({16}, rng);
  const Matrix<Real> observations = random_matrix(3, 64, rng).cast<Real>();
  const SmoothingRegularizer adversarial({.epsilon = 0.05, .weight = 1.0, .ascent_steps = 5});
  const SmoothingRegularizer random_start({.epsilon = 0.05, .weight = 1.0, .ascent_steps = 0});
  Rng noise(15);
  const Matrix<Real> attacked = adversarial.perturbed_observations(actor, observations, noise);
  const Matrix<Real> jittered = random_start.perturbed_observations(actor, observations, noise);
  // Each state's perturbation has L2 norm at most eps (an l_inf box would reach eps sqrt(3) in its corners).
  CHECK((attacked - observations).colwise().norm().maxCoeff() <= Real(0.05) * (1 + 1e-5));
  CHECK((jittered - observations).colwise().norm().maxCoeff() <= Real(0.05) * (1 + 1e-5));
  // The ascent ends on the sphere (the divergence grows outwards); the random start fills the ball, whose radii
  // have median eps 2^(-1/3) in 3 dimensions.
  const auto median_radius = [&](const Matrix<Real>& perturbed) {
    RowVector<Real> radii = (perturbed - observations).colwise().norm();
    std::sort(radii.data(), radii.data() + radii.size());
    return static_cast<double>(radii[radii.size() / 2]);
  };
  CHECK(median_radius(attacked) >= 0.05 * (1 - 1e-4));
  CHECK(median_radius(jittered) == Approx(0.05 * std::pow(2.0, -1.0 / 3)).epsilon(0.1));
  CHECK(adversarial.penalty(actor, observations, attacked, nullptr) >
        2 * adversarial.penalty(actor, observations, jittered, nullptr));
  CHECK_THROWS_WITH(SmoothingRegularizer({.epsilon = -1, .weight = 1, .ascent_steps = 1}),
                    Catch::Contains("smoothing_epsilon") && Catch::Contains(">= 0"));
}

TEST_CASE("The safety weight beta starts at its init and rises while Gamma exceeds d_bar, falls while below") {
  SafetyWeight rising(0.6931, 1e-2);
  CHECK(rising.value() == Approx(0.6931));
  const RowVector<Real> above = row({3.0, 2.0, 4.0}).cast<Real>();  // Gamma of a batch, d_bar 1.5
  double previous = rising.value();
  for (int step = 0; step < 20; ++step) {
    const double beta = rising.update(above, 1.5);
    CHECK(beta > previous);
    previous = beta;
  }
  SafetyWeight falling(0.6931, 1e-2);
  const RowVector<Real> below = row({0.1, 0.5, 0.2}).cast<Real>();
  previous = falling.value();
  for (int step = 0; step < 20; ++step) {
    const double beta = falling.update(below, 1.5);
    CHECK(beta < previous);
    CHECK(beta > 0);
    previous = beta;
  }
  CHECK_THROWS_WITH(SafetyWeight(0.0, 1e-3), Catch::Contains("beta_init") && Catch::Contains("> 0"));
}

TEST_CASE("WCSAC and WCSAC+ train briefly on SafetyHovership-v0 with finite critics and a moving beta") {
  const std::string algorithm = GENERATE("wcsac", "wcsac_plus");
  CAPTURE(algorithm);
  const std::string id = "SafetyHovership-v0";
  const auto env = make(id);
  const auto agent = make_quick_agent(algorithm, *env, 3);
  auto& wcsac = dynamic_cast<WcsacAgent&>(*agent);
  CHECK(wcsac.cvar_coefficient() == Approx(0.798).margin(5e-4));
  CHECK(wcsac.cost_threshold() ==
        Approx(per_step_cost_threshold(5.0, 0.99, env->spec().max_episode_steps)));
  harness::run_protocol(*agent, id, 3, {2000, 2000, 1, 5.0});
  CHECK(wcsac.gradient_steps() == 1810);  // 10 every 10 steps from step 200 on
  CHECK(std::isfinite(wcsac.safety_weight()));
  CHECK(wcsac.safety_weight() != Approx(0.6931));
  CHECK(wcsac.cost_mean_critic().parameters().values.allFinite());
  CHECK(wcsac.cost_variance_critic().parameters().values.allFinite());
  CHECK(wcsac.actor().parameters().values.allFinite());
}

TEST_CASE("A WCSAC run resumed from a checkpoint mid-epoch and mid-episode equals the uninterrupted run") {
  const std::string algorithm = GENERATE("wcsac", "wcsac_plus");
  CAPTURE(algorithm);
  const auto env = make("SafetyHovership-v0");
  const harness::Protocol protocol{1500, 750, 2, 5.0};
  // Step 937 is inside the second epoch.
  checkpoint_test::check_resume_equals_uninterrupted(
      [&] { return make_quick_agent(algorithm, *env, 7, protocol.steps); }, "SafetyHovership-v0", 7, protocol, 937);
}

TEST_CASE("WCSAC's actor safety gradient is (beta - damp) times d/da of mean Gamma(s, a) = Q_c + k sqrt(V_c)") {
  const auto env = make("SafetyHovership-v0");
  Json overrides = quick_config();
  overrides["activation"] = "tanh";  // smooth critics for finite differences
  overrides["risk_level"] = 0.1;      // a large k, so the variance term weighs
  const Json config = baselines::merge_config("wcsac", baselines::default_config("wcsac"), overrides);
  const harness::AgentContext context{env->spec(), env->observation_space(), env->action_space(), 5, config, 0};
  ExposedWcsac agent(context, config);
  harness::run_protocol(agent, "SafetyHovership-v0", 5, {400, 400, 1, 5.0});  // trained critics, Gamma(s, a_buf) set

  ReplayBatch batch;
  Rng rng(16);
  agent.replay().sample(8, rng, batch);
  ActorSample current;
  agent.actor().sample(batch.observations, &rng, current);
  Matrix<Real> analytic = Matrix<Real>::Zero(current.actions.rows(), current.actions.cols());
  agent.add_actor_safety_gradient(batch, current, analytic);

  const double k = agent.cvar_coefficient();
  const auto mean_gamma = [&](const Vector<double>& flat_actions) {
    const Matrix<Real> actions =
        Eigen::Map<const Matrix<double>>(flat_actions.data(), current.actions.rows(), current.actions.cols())
            .cast<Real>();
    QNetwork::Evaluation mean_evaluation;
    QNetwork::Evaluation variance_evaluation;
    const RowVector<Real> mean = agent.cost_mean_critic().value(batch.observations, actions, mean_evaluation);
    const RowVector<Real> variance =
        agent.cost_variance_critic().value(batch.observations, actions, variance_evaluation);
    return (mean.cast<double>().array() + k * variance.cast<double>().array().sqrt()).mean();
  };
  const Vector<double> at = Eigen::Map<const Vector<double>>(current.actions.cast<double>().eval().data(),
                                                              current.actions.size());
  const Vector<double> numeric = finite_difference_gradient(mean_gamma, at, 1e-2);
  const Vector<double> hook = Eigen::Map<const Vector<double>>(analytic.cast<double>().eval().data(), analytic.size());
  // The hook is w * numeric for the scalar w = beta - damp: project and compare.
  const double weight = hook.dot(numeric) / numeric.squaredNorm();
  // The scalar itself, from the agent's state: beta - damp_scale (d_bar - mean Gamma(s, a) over the replayed pairs).
  const double damp =
      config.at("damp_scale").get<double>() *
      (agent.cost_threshold() - static_cast<double>(agent.replayed_worst_case().mean()));
  const double expected = agent.safety_weight() - damp;
  CAPTURE(weight, expected, agent.safety_weight(), damp);
  REQUIRE(std::abs(damp) > 1e-3 * std::abs(agent.safety_weight()));  // damping weighs, so beta alone would fail
  CHECK(weight == Approx(expected).epsilon(1e-2));
  CHECK(relative_error(hook, weight * numeric) < 1e-2);
}
