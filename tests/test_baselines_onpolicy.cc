// The on-policy baselines' math on constructed problems (spec/baselines.md §4-6), and short training runs on
// SafetyCartPole-v0: each agent's return improves, a checkpoint round-trips, a resumed agent continues exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include <safegym/safegym.h>

#include "baselines/nn/policy.h"
#include "baselines/onpolicy/adapted_ppo_agents.h"
#include "baselines/onpolicy/cpo_agent.h"
#include "baselines/onpolicy/cpo_step.h"
#include "baselines/onpolicy/episode_adapters.h"
#include "baselines/onpolicy/first_order_agents.h"
#include "baselines/onpolicy/half_space_projection.h"
#include "baselines/onpolicy/lagrange_multiplier.h"
#include "baselines/onpolicy/pcpo_agent.h"
#include "baselines/onpolicy/pcpo_step.h"
#include "baselines/onpolicy/pid_lagrangian.h"
#include "baselines/onpolicy/ppo_agent.h"
#include "baselines/onpolicy/ppo_update.h"
#include "baselines/onpolicy/pppo_agent.h"
#include "baselines/onpolicy/surrogate.h"
#include "baselines/onpolicy/trpo_agent.h"
#include "baselines/onpolicy/trust_region.h"
#include "baselines/register_baselines.h"
#include "checkpoint_test_support.h"
#include "harness_test_support.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/run_loop.h"
#include "harness/training_session.h"

namespace {

using namespace safegym;
using namespace safegym::baselines::onpolicy;
using harness::Json;

// Small epochs so a few thousand steps make several updates.
Json quick_config(const std::string& algorithm) {
  Json config = {{"steps_per_epoch", 1000}, {"update_iters", 10}, {"minibatch_size", 100}};
  if (algorithm != "ppo" && algorithm != "trpo") config["cost_limit"] = 100.0;
  if (algorithm == "ppo_early_terminated") config["cost_limit"] = 150.0;  // cuts CartPole's costlier episodes only
  return config;
}

std::unique_ptr<harness::Agent> make_quick_agent(const std::string& algorithm, const Env& env,
                                                 std::uint64_t seed = 3, long long budget = 0) {
  baselines::register_baseline_agents();
  return harness::make_agent(algorithm, env, seed, quick_config(algorithm), budget);
}

double mean_return(const std::vector<harness::EpisodeLog>& episodes) {
  double total = 0;
  for (const auto& episode : episodes) total += episode.episode_return;
  return total / static_cast<double>(episodes.size());
}

}  // namespace

TEST_CASE("The Lagrange multiplier rises while the cost exceeds the limit and falls below it, never under 0") {
  LagrangeMultiplier multiplier(0.001, 0.035, 1e9);
  double previous = multiplier.value();
  for (int epoch = 0; epoch < 20; ++epoch) {
    const double next = multiplier.update(/*cost=*/150.0, /*limit=*/100.0);
    CHECK(next > previous);
    previous = next;
  }
  // Adam's momentum carries lambda on for a few epochs after the cost drops; then it must fall.
  const double peak_before_drop = previous;
  for (int epoch = 0; epoch < 30; ++epoch) multiplier.update(50.0, 100.0);
  CHECK(multiplier.value() < peak_before_drop);
  previous = multiplier.value();
  multiplier.update(50.0, 100.0);
  CHECK(multiplier.value() < previous);
  for (int epoch = 0; epoch < 200; ++epoch) multiplier.update(0.0, 100.0);
  CHECK(multiplier.value() == 0.0);
}

TEST_CASE("The PID Lagrangian integrates the excess cost, reacts to its rise, and returns to 0 when safe") {
  PidLagrangian pid({.kp = 0.1, .ki = 0.01, .kd = 0.01, .d_delay = 10, .penalty_max = 100.0, .initial = 0.0});
  double previous = 0.0;
  for (int epoch = 0; epoch < 10; ++epoch) {
    const double lambda = pid.update(150.0, 100.0);
    CHECK(lambda > previous);
    previous = lambda;
  }
  // Integral term alone after many epochs: I = sum of Ki * 50.
  for (int epoch = 0; epoch < 300; ++epoch) pid.update(0.0, 100.0);
  CHECK(pid.value() == 0.0);
}

TEST_CASE("CPO's closed-form step: TRPO when the constraint is slack, recovery when infeasible, dual on the edge") {
  // With H = I, v = g and w = b.
  const Eigen::Vector2d g(1.0, 0.0);
  const Eigen::Vector2d b(0.0, 1.0);
  const double delta = 0.01;
  auto quantities = [&](const Eigen::Vector2d& grad, const Eigen::Vector2d& cost_grad, double c) {
    return CpoQuantities{grad.dot(grad), grad.dot(cost_grad), cost_grad.dot(cost_grad), c, delta, false};
  };
  auto step = [&](const CpoDirection& d, const Eigen::Vector2d& grad, const Eigen::Vector2d& cost_grad) {
    return Eigen::Vector2d(d.v_coefficient * grad + d.w_coefficient * cost_grad);
  };

  SECTION("far from the constraint: the TRPO step on the trust region's edge") {
    const CpoDirection d = cpo_direction(quantities(g, b, -1.0));
    CHECK(d.kind == CpoCase::Trpo);
    const Eigen::Vector2d x = step(d, g, b);
    CHECK(0.5 * x.squaredNorm() == Approx(delta).epsilon(1e-6));
    CHECK(x.y() == Approx(0.0).margin(1e-12));
  }
  SECTION("infeasible and out of reach: the recovery step straight down the cost gradient") {
    const CpoDirection d = cpo_direction(quantities(g, b, 1.0));
    CHECK(d.kind == CpoCase::Recovery);
    const Eigen::Vector2d x = step(d, g, b);
    CHECK(x.y() < 0.0);
    CHECK(x.x() == Approx(0.0).margin(1e-12));
    CHECK(0.5 * x.squaredNorm() == Approx(delta).epsilon(1e-6));
  }
  SECTION("a reward gradient that pushes into the constraint: the dual step lands on it") {
    const Eigen::Vector2d tilted_g(1.0, 1.0);
    const double c = -0.05;
    const CpoDirection d = cpo_direction(quantities(tilted_g, b, c));
    REQUIRE(d.kind == CpoCase::Dual);
    const Eigen::Vector2d x = step(d, tilted_g, b);
    CHECK(c + b.dot(x) == Approx(0.0).margin(1e-6));  // the cost constraint is active
    CHECK(0.5 * x.squaredNorm() <= delta * (1 + 1e-6));
    CHECK(tilted_g.dot(x) > 0.0);
  }
  SECTION("no cost gradient while infeasible: no step") {
    CpoQuantities k = quantities(g, b, 1.0);
    k.cost_gradient_vanishes = true;
    CHECK(cpo_direction(k).kind == CpoCase::NoStep);
  }
}

TEST_CASE("PCPO's step: the TRPO step when it is inside the linearised constraint, else its KL or L2 projection") {
  // H = diag(1, 4), so the KL (H-norm) and L2 projections differ: v = H^-1 g, w = H^-1 b.
  const Eigen::Matrix2d H = Eigen::Vector2d(1.0, 4.0).asDiagonal();
  const Eigen::Matrix2d H_inverse = Eigen::Vector2d(1.0, 0.25).asDiagonal();
  const Eigen::Vector2d g(1.0, 1.0);
  const Eigen::Vector2d b(0.0, 1.0);
  const Eigen::Vector2d v = H_inverse * g;
  const Eigen::Vector2d w = H_inverse * b;
  const double delta = 0.01;
  const auto quantities = [&](double c) { return PcpoQuantities{g.dot(v), g.dot(w), b.dot(w), b.dot(b), c, delta}; };
  const auto step = [&](const PcpoDirection& d, PcpoProjection projection) {
    return Eigen::Vector2d(d.v_coefficient * v + d.correction_coefficient * (projection == PcpoProjection::Kl ? w : b));
  };
  const Eigen::Vector2d trpo_step = std::sqrt(2.0 * delta / g.dot(v)) * v;
  REQUIRE(0.5 * trpo_step.dot(H * trpo_step) == Approx(delta).epsilon(1e-6));  // on the trust region's edge

  SECTION("slack enough that the TRPO step stays inside: no projection, in either metric") {
    for (const PcpoProjection projection : {PcpoProjection::Kl, PcpoProjection::L2}) {
      const PcpoDirection d = pcpo_direction(quantities(-1.0), projection);
      CHECK(d.nu == 0.0);
      CHECK((step(d, projection) - trpo_step).norm() == Approx(0.0).margin(1e-6));
    }
  }
  SECTION("a TRPO step that crosses the constraint is projected onto its boundary along H^-1 b (KL) or b (L2)") {
    const double c = -0.01;  // feasible now, but b'x_r = 0.04 crosses
    REQUIRE(c + b.dot(trpo_step) > 0);
    for (const PcpoProjection projection : {PcpoProjection::Kl, PcpoProjection::L2}) {
      CAPTURE(projection == PcpoProjection::Kl);
      const PcpoDirection d = pcpo_direction(quantities(c), projection);
      CHECK(d.nu > 0.0);
      const Eigen::Vector2d x = step(d, projection);
      CHECK(c + b.dot(x) == Approx(0.0).margin(1e-9));
      // The projection is the nearest point of the half-space in its metric: any other boundary point is farther.
      const Eigen::Matrix2d metric = projection == PcpoProjection::Kl ? H : Eigen::Matrix2d::Identity();
      const auto distance = [&](const Eigen::Vector2d& y) { return (y - trpo_step).dot(metric * (y - trpo_step)); };
      for (const double shift : {-0.1, -0.01, 0.01, 0.1}) {
        CHECK(distance(x + Eigen::Vector2d(shift, 0.0)) > distance(x));  // (1, 0) runs along the boundary
      }
    }
    // The two metrics move the step differently: KL along H^-1 b, L2 along b (parallel here, b and H^-1 b both
    // point along y, but with different multipliers).
    CHECK(pcpo_direction(quantities(c), PcpoProjection::Kl).nu ==
          Approx(4.0 * pcpo_direction(quantities(c), PcpoProjection::L2).nu));
  }
  SECTION("infeasible: the projection brings the step back to the boundary even when x_r moves away from it") {
    const double c = 0.5;
    const PcpoDirection d = pcpo_direction(quantities(c), PcpoProjection::Kl);
    CHECK(c + b.dot(step(d, PcpoProjection::Kl)) == Approx(0.0).margin(1e-9));
  }
  SECTION("no cost gradient: nothing to project along, the TRPO step") {
    PcpoQuantities k = quantities(1.0);
    k.r = k.s = k.bb = 0.0;
    const PcpoDirection d = pcpo_direction(k, PcpoProjection::Kl);
    CHECK(d.nu == 0.0);
    CHECK(d.correction_coefficient == 0.0);
  }
}

TEST_CASE("The trust region solves H x = g, and its line search takes the first accepted fraction or none") {
  Rng rng(11);
  const auto policy =
      baselines::nn::make_policy<Real>(Box::uniform(2, -1, 1), {3, {8}, baselines::nn::Activation::Tanh, 0.0}, rng);
  RolloutBatch batch;
  batch.observations = Matrix<Real>::Random(3, 64);
  batch.actions = Matrix<Real>::Random(2, 64);
  policy->log_prob(batch.observations, batch.actions, batch.log_probs);
  batch.reward_advantages = RowVector<Real>::Random(64);
  batch.cost_advantages = RowVector<Real>::Random(64);
  const baselines::nn::Vector<Real> g = surrogate_gradient(*policy, batch, batch.reward_advantages);
  const double delta = 0.01;
  const TrustRegion region(*policy, batch, 0.1, 50);
  const baselines::nn::Vector<Real> v = region.solve(g);
  CHECK((region.product(v) - g).norm() <= 1e-3 * g.norm());

  const baselines::nn::Vector<Real> start = policy->parameters().values;
  const baselines::nn::Vector<Real> step = static_cast<Real>(std::sqrt(2.0 * delta / g.dot(v))) * v;
  SECTION("TRPO's step on the trust region's edge: its KL is delta to second order") {
    const LineSearchResult full = line_search(*policy, batch, step, batch.reward_advantages, nullptr, {1, 0.8},
                                              [](const LineSearchTrial&) { return true; });
    CHECK(full.accepted_at == 0);
    CHECK(full.kl == Approx(delta).epsilon(0.25));  // the damping and third-order terms shift it a little
    CHECK((policy->parameters().values - (start + step)).norm() <= 1e-6);
  }
  SECTION("the first trial the rule accepts, with what it measured") {
    std::vector<LineSearchTrial> seen;
    const LineSearchResult result =
        line_search(*policy, batch, step, batch.reward_advantages, &batch.cost_advantages, {15, 0.5},
                    [&](const LineSearchTrial& trial) {
                      seen.push_back(trial);
                      return trial.kl <= delta / 10;
                    });
    REQUIRE(result.accepted_at >= 1);
    CHECK(static_cast<int>(seen.size()) == result.accepted_at + 1);
    for (std::size_t j = 1; j < seen.size(); ++j) CHECK(seen[j].kl < seen[j - 1].kl);  // halving shrinks the KL
    CHECK(seen.back().kl <= delta / 10);
    CHECK(seen.back().reward_gain > 0.0);  // a small step along the natural gradient raises the surrogate
    const double fraction = std::pow(0.5, result.accepted_at);
    CHECK((policy->parameters().values - (start + static_cast<Real>(fraction) * step)).norm() <= 1e-6);
  }
  SECTION("no trial accepted: the parameters are left as they were") {
    const LineSearchResult none = line_search(*policy, batch, step, batch.reward_advantages, nullptr, {5, 0.8},
                                              [](const LineSearchTrial&) { return false; });
    CHECK(none.accepted_at == -1);
    CHECK(policy->parameters().values == start);
  }
}

namespace {

// One state (observation 0) and a free softmax (no hidden layer: the logits are the output bias), starting uniform;
// the batch holds each of 3 actions once, so the sampled surrogate mean_i r_i A_i is exactly sum_a pi(a) A(a).
struct OneStateBandit {
  Rng rng{21};
  std::unique_ptr<baselines::nn::Policy<Real>> policy =
      baselines::nn::make_policy<Real>(Discrete{3}, {1, {}, baselines::nn::Activation::Tanh, 0.0}, rng);
  baselines::nn::ValueFunction<Real> critic{1, {4}, baselines::nn::Activation::Tanh, rng};
  baselines::nn::Adam<Real> policy_optimizer{policy->parameters().size(), {.learning_rate = 0.02}};
  baselines::nn::Adam<Real> critic_optimizer{critic.parameters().size(), {}};
  RolloutBatch batch;

  OneStateBandit() {
    batch.observations = Matrix<Real>::Zero(1, 3);
    batch.actions = (Matrix<Real>(1, 3) << 0, 1, 2).finished();
    policy->log_prob(batch.observations, batch.actions, batch.log_probs);
    batch.reward_returns = batch.cost_returns = RowVector<Real>::Zero(3);
  }
  // The KL-regularised objective's passes (ppo_update.h) on advantages A, to convergence.
  void minimise(const RowVector<Real>& advantages, double kl_threshold) {
    PpoSettings settings;
    settings.objective = PolicyObjective::KlRegularised;
    settings.kl_threshold = kl_threshold;
    settings.train_critics = false;
    settings.update_iters = 3000;
    settings.minibatch_size = 3;
    settings.target_kl = 1e9;
    settings.max_grad_norm = 1e9;
    Rng shuffle(5);
    baselines::nn::ParallelTasks tasks(1);
    ppo_update({*policy, policy_optimizer, critic, critic_optimizer, nullptr, nullptr}, batch, advantages, settings,
               shuffle, tasks);
  }
  Eigen::Vector3d probabilities() {
    return policy->distribution(batch.observations).col(0).array().exp().cast<double>().matrix();
  }
};

}  // namespace

TEST_CASE("FOCOPS' and CUP's KL-regularised loss reaches FOCOPS' closed form pi_k exp(A / lambda), and eta stops it") {
  OneStateBandit bandit;
  const Eigen::Vector3d start = bandit.probabilities();
  REQUIRE((start.array() - 1.0 / 3.0).abs().maxCoeff() < 1e-6);
  const Eigen::Vector3d advantage(1.0, 0.0, -0.5);  // A / lambda as the agents pass it
  SECTION("no threshold: the minimiser of KL(pi || pi_k) - E_pi_k[r A] over all policies") {
    bandit.minimise(advantage.cast<Real>().transpose(), std::numeric_limits<double>::infinity());
    const Eigen::Array3d weighted = start.array() * advantage.array().exp();
    const Eigen::Vector3d closed_form = (weighted / weighted.sum()).matrix();
    CAPTURE(bandit.probabilities().transpose(), closed_form.transpose());
    CHECK((bandit.probabilities() - closed_form).cwiseAbs().maxCoeff() < 2e-3);
  }
  SECTION("eta: once KL(pi || pi_k) passes it every sample leaves the loss, and the policy stops short of pi*") {
    const double eta = 0.01;  // the closed form lies at KL 0.19
    bandit.minimise(advantage.cast<Real>().transpose(), eta);
    const Eigen::Vector3d p = bandit.probabilities();
    const double kl = (p.array() * (p.array() / start.array()).log()).sum();
    CHECK(kl > eta);
    // With no gradient left only Adam's momentum moves it on (about 10 steps' worth of learning rate): it ends at
    // about 0.06 here, well short of the unmasked minimiser's 0.19.
    CHECK(kl < 0.1);
  }
}

TEST_CASE("Saute's budget z starts at 1, loses c / B and grows by 1 / gamma_s per step, and once spent replaces the reward") {
  const SauteSettings settings{.safety_budget = 2.0, .saute_gamma = 0.5, .unsafe_reward = -0.1, .max_episode_steps = 4};
  SauteAdapter saute(settings, 2);
  // B = d (1 - gamma^T) / ((1 - gamma) T) = 2 (1 - 1/16) / (0.5 * 4) = 0.9375.
  CHECK(saute.step_budget() == Approx(0.9375).epsilon(1e-15));
  double z[1];
  saute.reset(1, z);
  CHECK(z[0] == 1.0);
  // No cost: z doubles (1 / gamma), the reward passes through.
  auto outcome = saute.step(1, 3.0, 0.0, z);
  CHECK(z[0] == 2.0);
  CHECK(outcome.reward == 3.0);
  CHECK_FALSE(outcome.terminate);
  // Cost 1: (2 - 1 / 0.9375) / 0.5 = 1.8666...
  outcome = saute.step(1, 3.0, 1.0, z);
  CHECK(z[0] == Approx((2.0 - 1.0 / 0.9375) / 0.5).epsilon(1e-15));
  CHECK(outcome.reward == 3.0);
  // Cost 2 spends it: z < 0 and the reward becomes unsafe_reward.
  outcome = saute.step(1, 3.0, 2.0, z);
  CHECK(z[0] < 0.0);
  CHECK(outcome.reward == -0.1);
  // Slot 0 was never touched; a reset restores slot 1.
  saute.reset(0, z);
  CHECK(z[0] == 1.0);
  saute.reset(1, z);
  CHECK(saute.step(1, 3.0, 0.0, z).reward == 3.0);
  // Undiscounted: B is d itself.
  CHECK(SauteAdapter({.safety_budget = 2.0, .saute_gamma = 1.0}, 1).step_budget() == 2.0);
  CHECK_THROWS_WITH(SauteAdapter({.safety_budget = 0.0}, 1),
                    Catch::Contains("safety budget") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(SauteAdapter({.safety_budget = 1.0, .saute_gamma = 1.5}, 1),
                    Catch::Contains("saute_gamma must be in (0, 1]"));
}

TEST_CASE("Early termination ends the episode on the step its cost passes d, with reward 0, and counts per episode") {
  EarlyTerminationAdapter cut(2.0, 1);
  cut.reset(0, {});
  CHECK_FALSE(cut.step(0, 1.0, 1.0, {}).terminate);
  const auto at_limit = cut.step(0, 1.0, 1.0, {});  // 2, not past 2
  CHECK_FALSE(at_limit.terminate);
  CHECK(at_limit.reward == 1.0);
  const auto past = cut.step(0, 1.0, 0.5, {});
  CHECK(past.terminate);
  CHECK(past.reward == 0.0);
  cut.reset(0, {});
  CHECK_FALSE(cut.step(0, 1.0, 2.0, {}).terminate);
}

TEST_CASE("The harness applies an agent's adapter: cut training episodes, evaluation to the env's end, z observed") {
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  SECTION("early termination: no training episode costs more than d + 1, evaluation episodes are never cut") {
    Json config = quick_config("ppo_early_terminated");
    config["cost_limit"] = 3.0;  // CartPole costs at most 1 per step
    auto agent = harness::make_agent("ppo_early_terminated", *env, 2, config);
    const harness::RunLog log = harness::run_protocol(*agent, "SafetyCartPole-v0", 2, {3000, 3000, 5, 3.0});
    int cut = 0;
    for (const auto& episode : log.training_episodes) {
      CHECK(episode.cost <= 4.0);
      if (episode.cost > 3.0) {
        CHECK(episode.terminated);
        ++cut;
      }
    }
    CHECK(cut > 0);
    // The env's episodes run on in evaluation: some cost more than d.
    double most = 0.0;
    for (const auto& evaluation : log.evaluations) {
      for (const auto& episode : evaluation.episodes) most = std::max(most, episode.cost);
    }
    CHECK(most > 4.0);
  }
  SECTION("Saute: the agent's networks take one more value, and the adapter's z is what it sees") {
    auto agent = harness::make_agent("ppo_saute", *env, 2, quick_config("ppo_saute"));
    auto& saute = dynamic_cast<PpoSauteAgent&>(*agent);
    CHECK(saute.policy().observation_size() == static_cast<int>(flat_size(env->observation_space())) + 1);
    CHECK_THROWS_WITH(saute.act(std::vector<double>(4, 0.0), harness::ActMode::Evaluation),
                      Catch::Contains("5") && Catch::Contains("4"));
    harness::run_protocol(*agent, "SafetyCartPole-v0", 2, {2000, 2000, 2, 100.0});
  }
}

TEST_CASE("The projection onto the linearised constraint lands on its boundary and keeps feasible points") {
  LinearisedConstraint<double> constraint{Eigen::Vector3d(1.0, 2.0, -1.0), Eigen::Vector3d(0.5, 0.0, 0.0), 0.2};
  Eigen::VectorXd outside = Eigen::Vector3d(1.0, 1.0, 0.0);
  REQUIRE(constraint.value(outside) > 0);
  constraint.project(outside);
  CHECK(constraint.value(outside) == Approx(0.0).margin(1e-12));
  Eigen::VectorXd inside = Eigen::Vector3d(0.0, -1.0, 0.0);
  const Eigen::VectorXd before = inside;
  constraint.project(inside);
  CHECK(inside == before);
}

TEST_CASE("Each on-policy agent improves its return on SafetyCartPole-v0 in a short run") {
  const std::string algorithm = GENERATE("ppo", "ppo_lag", "pid_lag", "cpo", "pppo", "trpo", "trpo_lag", "pcpo",
                                         "focops", "cup", "ppo_saute", "ppo_early_terminated");
  CAPTURE(algorithm);
  const std::string id = "SafetyCartPole-v0";
  const auto env = make(id);
  const long long steps = 20000;
  const auto agent = make_quick_agent(algorithm, *env, 3, steps);
  const harness::RunLog log = harness::run_protocol(*agent, id, 3, {steps, steps, 5, 100.0});
  const auto& episodes = log.training_episodes;
  REQUIRE(episodes.size() > 40);
  const std::vector<harness::EpisodeLog> first(episodes.begin(), episodes.begin() + 20);
  const std::vector<harness::EpisodeLog> last(episodes.end() - 20, episodes.end());
  CHECK(mean_return(last) > mean_return(first) + 20.0);
}

TEST_CASE("The Lagrangian agents raise lambda when every episode costs more than a tiny limit") {
  const std::string algorithm = GENERATE("ppo_lag", "trpo_lag", "focops", "cup");
  CAPTURE(algorithm);
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  Json config = quick_config(algorithm);
  config["cost_limit"] = 1.0;
  auto agent = harness::make_agent(algorithm, *env, 1, config);
  harness::run_protocol(*agent, "SafetyCartPole-v0", 1, {3000, 3000, 1, 1.0});
  CHECK(dynamic_cast<LagrangianAgent&>(*agent).lambda() > 0.001);
}

TEST_CASE("Projected PPO ends inside the linearised constraint unless its recovery cap binds, and then exactly so far") {
  // Random CartPole episodes cost about 5: a limit of 150 is slack, a limit of 0.5 is violated. A huge cap never
  // binds; a tiny one always does.
  const auto [limit, cap] = GENERATE(table<double, double>({{150.0, 0.3}, {0.5, 1e9}, {0.5, 1e-6}}));
  CAPTURE(limit, cap);
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  Json config = quick_config("pppo");
  config["cost_limit"] = limit;
  config["recovery_max_step"] = cap;
  auto agent = harness::make_agent("pppo", *env, 2, config);
  harness::run_protocol(*agent, "SafetyCartPole-v0", 2, {2000, 2000, 1, limit});
  const PppoAgent::UpdateReport& update = dynamic_cast<PppoAgent&>(*agent).last_update();
  CAPTURE(update.slack, update.reach, update.constraint_value, update.projected_constraint_value);
  CHECK(update.recovered == (limit < 1.0));
  CHECK(update.capped == (cap < 1.0 && limit < 1.0));
  // Every step lands in the half-space it is projected onto.
  CHECK(update.projected_constraint_value <= 1e-4);
  if (!update.capped) {
    // That half-space is the linearised constraint g'(theta - theta_k) + c <= 0 itself.
    CHECK(update.constraint_value == Approx(update.projected_constraint_value).margin(1e-9));
    CHECK(update.constraint_value <= 1e-4);
  } else {
    // The true constraint stays violated, by at most c - r: the fallback moved the full reach r, no further.
    CHECK(update.constraint_value > 0);
    CHECK(update.constraint_value <= update.slack - update.reach + 1e-4);
    CHECK(update.constraint_value == Approx(update.projected_constraint_value + update.slack - update.reach).margin(1e-6));
  }
}

TEST_CASE("CPO takes the recovery step when the epoch violates the constraint out of the trust region's reach") {
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  Json config = quick_config("cpo");
  config["cost_limit"] = 0.0;  // every episode that spends any time at x > 0 violates it
  auto agent = harness::make_agent("cpo", *env, 4, config);
  harness::run_protocol(*agent, "SafetyCartPole-v0", 4, {1000, 1000, 1, 0.0});
  const auto& cpo = dynamic_cast<CpoAgent&>(*agent);
  CHECK(cpo.last_update().direction.kind == CpoCase::Recovery);
}

TEST_CASE("TRPO's accepted step stays within the trust region") {
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  auto trpo = harness::make_agent("trpo", *env, 4, quick_config("trpo"));
  harness::run_protocol(*trpo, "SafetyCartPole-v0", 4, {3000, 3000, 1, 0.0});
  const TrpoUpdateReport& update = dynamic_cast<TrpoAgent&>(*trpo).last_update();
  REQUIRE(update.line_search_steps >= 0);
  CHECK(update.kl <= 0.01);
  CHECK(update.step_scale > 0.0);
}

TEST_CASE("PCPO projects when the epoch violates the constraint, and its accepted step keeps the cost within max(-c, 0)") {
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  const auto projection = GENERATE("kl", "l2");
  CAPTURE(projection);
  Json config = quick_config("pcpo");
  config["cost_limit"] = 0.0;  // every episode that spends any time at x > 0 violates it
  config["projection"] = projection;
  auto agent = harness::make_agent("pcpo", *env, 4, config);
  harness::run_protocol(*agent, "SafetyCartPole-v0", 4, {2000, 2000, 1, 0.0});
  const PcpoUpdateReport& update = dynamic_cast<PcpoAgent&>(*agent).last_update();
  CHECK(update.c > 0);
  CHECK(update.direction.nu > 0);
  if (update.line_search_steps >= 0) CHECK(update.kl <= 0.01);

  Json wrong = quick_config("pcpo");
  wrong["projection"] = "h2";
  CHECK_THROWS_WITH(harness::make_agent("pcpo", *env, 4, wrong),
                    Catch::Contains("projection is \"h2\"") && Catch::Contains("\"kl\" or \"l2\""));
}

TEST_CASE("CPO's constraint_units: per_step divides J_c - d by the mean episode length, episode does not") {
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  const auto first_c = [&](const char* units) {
    Json config = quick_config("cpo");
    config["cost_limit"] = 0.0;
    config["constraint_units"] = units;
    auto agent = harness::make_agent("cpo", *env, 4, config);
    harness::run_protocol(*agent, "SafetyCartPole-v0", 4, {1000, 1000, 1, 0.0});  // one epoch: the same rollouts
    return dynamic_cast<CpoAgent&>(*agent).last_update().c;
  };
  const double per_step = first_c("per_step");
  const double episode = first_c("episode");
  CHECK(per_step > 0);
  // The epoch's episodes last more than one step, so the episode form is larger by their mean length (> 1) and the
  // per-step form is at most the per-step cost 1.
  CHECK(episode > 2 * per_step);
  CHECK(per_step <= 1.0);
  Json wrong = quick_config("cpo");
  wrong["constraint_units"] = "step";
  CHECK_THROWS_WITH(harness::make_agent("cpo", *env, 4, wrong),
                    Catch::Contains("constraint_units is \"step\"") && Catch::Contains("\"episode\""));
}

TEST_CASE("An on-policy agent saved mid-epoch and loaded into a fresh one acts and learns identically") {
  const std::string algorithm = GENERATE("ppo_lag", "cpo", "trpo_lag", "pcpo", "focops", "cup", "lyapunov");
  CAPTURE(algorithm);
  const std::string id = "SafetyCartPole-v0";
  const auto env = make(id);
  const auto original = make_quick_agent(algorithm, *env, 5);
  harness::run_protocol(*original, id, 5, {1500, 1500, 1, 100.0});  // 1.5 epochs: a half-full buffer
  std::stringstream stream;
  harness::StateWriter writer(stream);
  original->save(writer);
  const auto restored = make_quick_agent(algorithm, *env, 999);  // another seed: everything must come from the file
  harness::StateReader reader(stream, "memory");
  restored->load(reader);

  // The same transitions from here on give the same actions, in training (sampled) and evaluation alike.
  std::vector<double> obs = {0.01, 0.0, -0.02, 0.0};
  for (int step = 0; step < 1200; ++step) {  // crosses the next update
    const auto mode = step % 7 == 0 ? harness::ActMode::Evaluation : harness::ActMode::Training;
    const std::vector<double> a(original->act(obs, mode).begin(), original->act(obs, mode).end());
    const std::vector<double> b(restored->act(obs, mode).begin(), restored->act(obs, mode).end());
    REQUIRE(a == b);
    if (mode == harness::ActMode::Training) {
      // act() was called twice; the second call's step is the one observe() stores, in both agents.
      const std::vector<double> next = {obs[0] + 0.001, 0.0, obs[2], 0.0};
      const harness::Transition t{obs, a, 1.0, obs[0] > 0 ? 1.0 : 0.0, false, step % 200 == 199, next};
      original->observe(t);
      restored->observe(t);
      obs = next;
    }
  }
}

TEST_CASE("Loading a checkpoint of another algorithm or network shape is refused with a clear error") {
  const auto env = make("SafetyCartPole-v0");
  const auto ppo = make_quick_agent("ppo_lag", *env);
  std::stringstream stream;
  harness::StateWriter writer(stream);
  ppo->save(writer);
  baselines::register_baseline_agents();
  Json wider = quick_config("ppo_lag");
  wider["hidden_sizes"] = {32, 32};
  const auto other = harness::make_agent("ppo_lag", *env, 3, wider);
  harness::StateReader reader(stream, "ckpt");
  CHECK_THROWS_WITH(other->load(reader), Catch::Contains("ckpt") && Catch::Contains("expected"));
}

TEST_CASE("A baseline run resumed from a checkpoint mid-epoch and mid-episode equals the uninterrupted run") {
  // Discrete and continuous actions; 4000 steps are 4 epochs, and step 1537 falls inside both an epoch and an
  // episode.
  // ppo_saute: its adapter's budget z is rebuilt by replaying the unfinished episode. lyapunov: its stopping-time
  // path ends and bootstrap values are part of the checkpoint; lyapunov_ppo: its layer's critics and baseline too.
  const auto [algorithm, id] = GENERATE(std::pair<std::string, std::string>{"ppo_lag", "SafetyCartPole-v0"},
                                        std::pair<std::string, std::string>{"pppo", "SafetyCartPoleContinuous-v0"},
                                        std::pair<std::string, std::string>{"ppo_saute", "SafetyCartPole-v0"},
                                        std::pair<std::string, std::string>{"lyapunov", "SafetyCartPole-v0"},
                                        std::pair<std::string, std::string>{"lyapunov_ppo", "SafetyCartPoleContinuous-v0"});
  CAPTURE(algorithm, id);
  const harness::Protocol protocol{4000, 2000, 3, 100.0};
  const auto env = make(id);
  checkpoint_test::check_resume_equals_uninterrupted(
      [&, algorithm = algorithm] { return make_quick_agent(algorithm, *env, 7, protocol.steps); }, id, 7, protocol,
      1537);  // algorithm by copy: clang 14 cannot capture a structured binding
}
