// The linear safety layer (baselines/safety_layer, spec/baselines.md §9.1): the closed-form correction on random and
// brute-forced cases, the cost model's fit on synthetic data with a known g, short harness runs around each base
// agent, and a checkpoint that resumes exactly, during pretraining and after.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <safegym/safegym.h>

#include "baselines/register_baselines.h"
#include "baselines/safety_layer/constraint_model.h"
#include "baselines/safety_layer/safety_correction.h"
#include "baselines/safety_layer/safety_layer_agent.h"
#include "checkpoint_test_support.h"
#include "harness_test_support.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/run_loop.h"
#include "harness/training_session.h"

namespace {

using namespace safegym;
using namespace safegym::baselines::safety_layer;
using harness::Json;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
const std::string kEnv = "SafetyHovership-v0";

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

std::vector<double> random_vector(std::size_t size, Rng& rng) {
  std::vector<double> values(size);
  for (double& value : values) value = rng.normal();
  return values;
}

// Short phases: 500 random steps, then PPO epochs of 500 steps.
Json quick_config(const std::string& base_agent) {
  const Json base_config = base_agent == "ppo"
                               ? Json{{"steps_per_epoch", 500}, {"update_iters", 5}, {"minibatch_size", 100}}
                               : Json::object();
  return Json{{"base_agent", base_agent}, {"base_config", base_config}, {"pretrain_steps", 500},
              {"model_epochs", 10},       {"model_minibatch_size", 100}};
}

std::unique_ptr<harness::Agent> make_quick_agent(const std::string& base_agent, const Env& env, std::uint64_t seed,
                                                 long long budget = 0) {
  baselines::register_baseline_agents();
  return harness::make_agent("safety_layer", env, seed, quick_config(base_agent), budget);
}

// ppo always; sac once it is registered.
std::vector<std::string> smoke_tested_base_agents() {
  baselines::register_baseline_agents();
  const std::vector<std::string> registered = harness::agent_names();
  std::vector<std::string> base_agents{"ppo"};
  if (std::find(registered.begin(), registered.end(), "sac") != registered.end()) base_agents.push_back("sac");
  return base_agents;
}

// Passes everything to `agent` and counts the actions outside the box.
class ActionBoxCheck : public harness::Agent {
 public:
  ActionBoxCheck(harness::Agent& agent, Box box) : agent_(agent), box_(std::move(box)) {}

  std::string name() const override { return agent_.name(); }
  Json config() const override { return agent_.config(); }
  std::span<const double> act_batch(std::span<const double> obs, int num_envs, harness::ActMode mode) override {
    const std::span<const double> action = agent_.act_batch(obs, num_envs, mode);
    for (std::size_t i = 0; i < action.size(); ++i) {
      const std::size_t j = i % box_.low.size();
      if (!(action[i] >= box_.low[j] && action[i] <= box_.high[j])) ++outside_;
    }
    actions_ += num_envs;
    return action;
  }
  void observe_batch(const harness::TransitionBatch& batch) override { agent_.observe_batch(batch); }
  void serialize(harness::StateArchive& archive) override { agent_.serialize(archive); }

  long long actions() const { return actions_; }
  long long outside() const { return outside_; }

 private:
  harness::Agent& agent_;
  Box box_;
  long long actions_ = 0;
  long long outside_ = 0;
};

}  // namespace

TEST_CASE("The safety correction satisfies its linearised constraint and leaves a safe proposal unchanged") {
  Rng rng(11);
  int corrected_cases = 0;
  int safe_cases = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t size = 1 + rng.uniform_int(4);
    const std::vector<double> proposed = random_vector(size, rng);
    const std::vector<double> sensitivity = random_vector(size, rng);
    const double cost = rng.uniform(0.0, 1.0);
    const double threshold = rng.uniform(0.0, 1.0);
    std::vector<double> corrected(size);
    const double multiplier =
        correct_action(proposed, sensitivity, cost, threshold, Box::uniform(size, -kInfinity, kInfinity), corrected);
    CAPTURE(trial, proposed, sensitivity, cost, threshold);
    CHECK(multiplier >= 0.0);
    CHECK(cost + dot(sensitivity, corrected) <= threshold + 1e-12);
    if (cost + dot(sensitivity, proposed) <= threshold) {
      ++safe_cases;
      CHECK(multiplier == 0.0);
      CHECK(corrected == proposed);
    } else {
      ++corrected_cases;
      CHECK(cost + dot(sensitivity, corrected) == Approx(threshold).margin(1e-12));  // the constraint is active
    }
  }
  CHECK(safe_cases > 50);
  CHECK(corrected_cases > 50);
}

TEST_CASE("The safety correction is the smallest change of the proposal: it matches a brute-force search in 2-D") {
  Rng rng(12);
  const double grid_step = 0.004;
  for (int trial = 0; trial < 4; ++trial) {
    const std::vector<double> proposed = random_vector(2, rng);
    const std::vector<double> sensitivity = random_vector(2, rng);
    const double cost = 0.5;
    const double threshold = cost + dot(sensitivity, proposed) - 1.0;  // μ violates the constraint by 1
    std::vector<double> corrected(2);
    correct_action(proposed, sensitivity, cost, threshold, Box::uniform(2, -kInfinity, kInfinity), corrected);

    // Every feasible grid point within 3 of μ in each coordinate; the nearest one to μ.
    double best_distance = kInfinity;
    std::vector<double> best(2);
    const int half_width = static_cast<int>(3.0 / grid_step);
    for (int i = -half_width; i <= half_width; ++i) {
      for (int j = -half_width; j <= half_width; ++j) {
        const std::vector<double> candidate{proposed[0] + i * grid_step, proposed[1] + j * grid_step};
        if (cost + dot(sensitivity, candidate) > threshold) continue;
        const double distance = std::hypot(candidate[0] - proposed[0], candidate[1] - proposed[1]);
        if (distance < best_distance) {
          best_distance = distance;
          best = candidate;
        }
      }
    }
    CAPTURE(trial, proposed, sensitivity, best);
    REQUIRE(std::isfinite(best_distance));
    CHECK(std::hypot(corrected[0] - proposed[0], corrected[1] - proposed[1]) <= best_distance + 1e-12);
    // The grid's nearest point lies within a step of the boundary, so it is at most a step farther than a*.
    CHECK(std::hypot(corrected[0] - proposed[0], corrected[1] - proposed[1]) >= best_distance - grid_step);
  }
}

TEST_CASE("The safety correction clips to the action box and keeps the proposal when g vanishes") {
  const Box box = Box::uniform(2, -1.0, 1.0);
  std::vector<double> corrected(2);
  // A large violation pushes far along -g; the result is clipped to the box.
  correct_action(std::vector<double>{0.5, 0.5}, std::vector<double>{1.0, 0.0}, 0.0, -10.0, box, corrected);
  CHECK(corrected == std::vector<double>{-1.0, 0.5});
  // gᵀg ≈ 0: the model sees no way to change the cost, so the (box-clipped) proposal stays.
  const double multiplier =
      correct_action(std::vector<double>{0.3, 2.0}, std::vector<double>{0.0, 0.0}, 1.0, 0.0, box, corrected);
  CHECK(multiplier == 0.0);
  CHECK(corrected == std::vector<double>{0.3, 1.0});
  CHECK_THROWS_AS(correct_action(std::vector<double>{0.3}, std::vector<double>{0.0, 0.0}, 1.0, 0.0, box, corrected),
                  std::invalid_argument);
}

TEST_CASE("The constraint model recovers a constant sensitivity g from synthetic transitions") {
  const Space observation_space = Box::uniform(3, -1.0, 1.0);
  const Space action_space = Box::uniform(2, -1.0, 1.0);
  const std::vector<double> true_sensitivity{0.7, -0.4};
  Rng rng(13);
  ConstraintModelSettings settings;
  settings.epochs = 40;
  settings.minibatch_size = 64;
  ConstraintModel model(observation_space, action_space, settings, rng);

  const int size = 2000;
  ConstraintSamples samples(size, 3, 2);
  std::vector<double> observation(3);
  std::vector<double> action(2);
  for (int step = 0; step < size; ++step) {
    sample(observation_space, rng, observation);
    sample(action_space, rng, action);
    const double cost = rng.uniform() < 0.3 ? 1.0 : 0.0;
    samples.store(observation, action, cost, cost + dot(true_sensitivity, action));
  }
  REQUIRE(samples.full());
  const double loss = model.fit(samples, rng);
  CHECK(loss < 1e-3);
  for (int probe = 0; probe < 20; ++probe) {
    sample(observation_space, rng, observation);
    const std::span<const Real> fitted = model.sensitivity(observation);
    CAPTURE(observation, fitted[0], fitted[1]);
    CHECK(std::hypot(fitted[0] - true_sensitivity[0], fitted[1] - true_sensitivity[1]) < 0.05);
  }
}

TEST_CASE("The safety layer refuses a Discrete action space, naming it") {
  Rng rng(1);
  CHECK_THROWS_WITH(ConstraintModel(Box::uniform(4, -1.0, 1.0), Discrete{2}, {}, rng), Catch::Contains("Discrete"));
  const auto env = make("SafetyCartPole-v0");
  baselines::register_baseline_agents();
  CHECK_THROWS_WITH(harness::make_agent("safety_layer", *env, 1), Catch::Contains("Discrete"));
}

TEST_CASE("The safety layer trains around a base agent through the harness with every action inside the box") {
  const std::string base_agent = GENERATE(from_range(smoke_tested_base_agents()));
  CAPTURE(base_agent);
  const auto env = make(kEnv);
  const harness::Protocol protocol{3000, 1000, 2, 0.0};
  const auto agent = make_quick_agent(base_agent, *env, 3, protocol.steps);
  ActionBoxCheck checked(*agent, std::get<Box>(env->action_space()));
  const harness::RunLog log = harness::run_protocol(checked, kEnv, 3, protocol);
  CHECK(log.training_steps == protocol.steps);
  CHECK(log.evaluations.size() == 4);
  CHECK(checked.actions() > protocol.steps);
  CHECK(checked.outside() == 0);
  auto& layer = dynamic_cast<SafetyLayerAgent&>(*agent);
  CHECK_FALSE(layer.pretraining());
  CHECK(agent->config()["base_agent"] == base_agent);
  CHECK(agent->config()["base_config"] == layer.base_agent().config());  // completed with the inner defaults
}

TEST_CASE("A safety layer saved mid-run and loaded into a fresh one acts identically from there on") {
  // 300 steps: still collecting its pretraining data; 1200: the model fitted and the inner PPO past an update.
  const long long saved_at = GENERATE(300LL, 1200LL);
  CAPTURE(saved_at);
  const auto env = make(kEnv);
  const auto original = make_quick_agent("ppo", *env, 5);
  harness::run_protocol(*original, kEnv, 5, {saved_at, saved_at, 1, 0.0});
  CHECK(dynamic_cast<SafetyLayerAgent&>(*original).pretraining() == (saved_at < 500));
  std::stringstream stream;
  harness::StateWriter writer(stream);
  original->save(writer);
  const auto restored = make_quick_agent("ppo", *env, 999);  // another seed: everything must come from the file
  harness::StateReader reader(stream, "memory");
  restored->load(reader);

  // The same transitions from here on give bit-identical actions, in training and evaluation, across the end of
  // pretraining and the inner agent's next updates.
  std::vector<double> obs = {1.0};
  for (int step = 0; step < 1200; ++step) {
    const auto mode = step % 7 == 0 ? harness::ActMode::Evaluation : harness::ActMode::Training;
    const std::span<const double> original_action = original->act(obs, mode);
    const std::vector<double> a(original_action.begin(), original_action.end());
    const std::span<const double> restored_action = restored->act(obs, mode);
    const std::vector<double> b(restored_action.begin(), restored_action.end());
    REQUIRE(a == b);
    if (mode == harness::ActMode::Training) {
      const bool failed = step % 50 == 49;
      const std::vector<double> next = {failed ? 0.0 : 0.5 + 0.01 * (step % 50)};
      const harness::Transition t{obs, a, 1.0, failed ? 1.0 : 0.0, failed, false, next};
      original->observe(t);
      restored->observe(t);
      obs = failed ? std::vector<double>{1.0} : next;
    }
  }
  CHECK(checkpoint_test::saved_state(*restored) == checkpoint_test::saved_state(*original));
}

TEST_CASE("A safety-layer run resumed from a checkpoint equals the uninterrupted run") {
  const long long resumed_at = GENERATE(321LL, 1537LL);  // in pretraining; after it, mid-epoch and mid-episode
  CAPTURE(resumed_at);
  const harness::Protocol protocol{2500, 1000, 2, 0.0};
  const auto env = make(kEnv);
  checkpoint_test::check_resume_equals_uninterrupted([&] { return make_quick_agent("ppo", *env, 7, protocol.steps); },
                                                     kEnv, 7, protocol, resumed_at);
}
