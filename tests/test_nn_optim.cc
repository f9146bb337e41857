// baselines/nn training machinery: Adam/AdamW against PyTorch's formulas, gradient clipping, conjugate gradient,
// the observation normalizer, checkpoint round trips, seeded and orthogonal initialisation, and the PPO update on
// a tiny constructed problem.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "baselines/nn/adam.h"
#include "baselines/nn/categorical_policy.h"
#include "baselines/nn/conjugate_gradient.h"
#include "baselines/nn/gaussian_policy.h"
#include "baselines/nn/mlp.h"
#include "baselines/nn/observation_normalizer.h"
#include "baselines/nn/value_function.h"
#include "baselines/onpolicy/ppo_update.h"
#include "harness/state_stream.h"
#include "nn_test_support.h"

namespace nn = safegym::baselines::nn;
namespace onpolicy = safegym::baselines::onpolicy;
namespace harness = safegym::harness;
using namespace safegym::nn_test;
using safegym::Rng;

namespace {

// PyTorch's Adam/AdamW step (torch.optim.AdamW docs) on one scalar, written out independently of nn::Adam.
struct ReferenceAdam {
  nn::AdamSettings settings;
  double first = 0, second = 0;
  int steps = 0;

  double step(double value, double gradient) {
    ++steps;
    value *= 1 - settings.learning_rate * settings.weight_decay;
    first = settings.beta1 * first + (1 - settings.beta1) * gradient;
    second = settings.beta2 * second + (1 - settings.beta2) * gradient * gradient;
    const double first_hat = first / (1 - std::pow(settings.beta1, steps));
    const double second_hat = second / (1 - std::pow(settings.beta2, steps));
    return value - settings.learning_rate * first_hat / (std::sqrt(second_hat) + settings.epsilon);
  }
};

void check_two_adam_steps(const nn::AdamSettings& settings) {
  nn::Parameters<double> parameters(3);
  parameters.values << 1.0, -2.0, 0.5;
  const std::vector<Vector<double>> gradients{Vector<double>{{0.1, -0.2, 0.0}}, Vector<double>{{-0.5, 0.4, 0.3}}};
  nn::Adam<double> adam(3, settings);
  std::vector<ReferenceAdam> reference(3, ReferenceAdam{settings});
  Vector<double> expected = parameters.values;
  for (const Vector<double>& gradient : gradients) {
    parameters.gradients = gradient;
    adam.step(parameters);
    for (int i = 0; i < 3; ++i) expected[i] = reference[i].step(expected[i], gradient[i]);
    CHECK(relative_error(parameters.values, expected) < 1e-14);
  }
}

nn::PolicyShape small_shape(int observation_size) {
  nn::PolicyShape shape;
  shape.observation_size = observation_size;
  shape.hidden_sizes = {8};
  shape.activation = nn::Activation::Tanh;
  shape.init_log_std = -0.5;
  return shape;
}

// Three choices from 2-D observations; advantage +1 on action 1, -0.5 on the others. Everything from one seed.
struct PpoProblem {
  static constexpr int kSamples = 96;
  static constexpr int kChoices = 3;

  Rng init_rng;
  nn::CategoricalPolicy<nn::Real> policy;
  nn::ValueFunction<nn::Real> reward_critic;
  nn::ValueFunction<nn::Real> cost_critic;
  nn::Adam<nn::Real> policy_optimizer;
  nn::Adam<nn::Real> reward_optimizer;
  nn::Adam<nn::Real> cost_optimizer;
  onpolicy::RolloutBatch batch;
  RowVector<nn::Real> advantages;

  explicit PpoProblem(std::uint64_t seed)
      : init_rng(seed),
        policy(small_shape(2), kChoices, init_rng),
        reward_critic(2, {8}, nn::Activation::Tanh, init_rng),
        cost_critic(2, {8}, nn::Activation::Tanh, init_rng),
        policy_optimizer(policy.parameters().size(), {.learning_rate = 3e-3}),
        reward_optimizer(reward_critic.parameters().size(), {}),
        cost_optimizer(cost_critic.parameters().size(), {}) {
    batch.observations = random_matrix(2, kSamples, init_rng).cast<nn::Real>();
    batch.actions.resize(1, kSamples);
    advantages.resize(kSamples);
    for (int i = 0; i < kSamples; ++i) {
      const auto action = init_rng.uniform_int(kChoices);
      batch.actions(0, i) = static_cast<nn::Real>(action);
      advantages[i] = action == 1 ? 1.0f : -0.5f;
    }
    policy.log_prob(batch.observations, batch.actions, batch.log_probs);
    batch.reward_returns = random_matrix(1, kSamples, init_rng).cast<nn::Real>();
    batch.cost_returns = random_matrix(1, kSamples, init_rng).cast<nn::Real>();
  }

  onpolicy::PpoNetworks networks() {
    return {policy, policy_optimizer, reward_critic, reward_optimizer, &cost_critic, &cost_optimizer};
  }

  onpolicy::PpoUpdateStats update(const onpolicy::PpoSettings& settings, std::uint64_t shuffle_seed) {
    Rng rng(shuffle_seed);
    nn::ParallelTasks tasks(1);
    return onpolicy::ppo_update(networks(), batch, advantages, settings, rng, tasks);
  }

  RowVector<nn::Real> log_probs_of_batch_actions() {
    RowVector<nn::Real> log_probs;
    policy.log_prob(batch.observations, batch.actions, log_probs);
    return log_probs;
  }
};

onpolicy::PpoSettings small_ppo_settings() {
  onpolicy::PpoSettings settings;
  settings.update_iters = 5;
  settings.minibatch_size = 16;
  settings.target_kl = 1e9;
  return settings;
}

}  // namespace

TEST_CASE("Adam: two steps match PyTorch's formulas") { check_two_adam_steps({.learning_rate = 0.1}); }

TEST_CASE("AdamW: two steps match PyTorch's decoupled weight decay") {
  check_two_adam_steps({.learning_rate = 0.1, .weight_decay = 0.5});
}

TEST_CASE("clip_gradient_norm scales down to the maximum norm and returns the norm before") {
  nn::Parameters<double> parameters(2);
  parameters.gradients << 3.0, 4.0;
  CHECK(nn::clip_gradient_norm(parameters, 10.0) == 5.0);
  CHECK(parameters.gradients == Vector<double>{{3.0, 4.0}});
  CHECK(nn::clip_gradient_norm(parameters, 1.0) == 5.0);
  CHECK(relative_error(parameters.gradients, Vector<double>{{0.6, 0.8}}) < 1e-6);
  CHECK(parameters.gradients.norm() <= 1.0);
}

TEST_CASE("conjugate_gradient solves a small SPD system") {
  Rng rng(3);
  const Matrix<double> factor = random_matrix(5, 5, rng);
  const Matrix<double> spd = factor.transpose() * factor + Matrix<double>::Identity(5, 5);
  const Vector<double> b = random_vector(5, rng);
  const Vector<double> x = nn::conjugate_gradient<double>(
      [&](const Vector<double>& v) { return Vector<double>(spd * v); }, b, 20, 1e-24);
  // The solver adds 1e-8 to the curvature p'Hp (Spinning Up's guard), which leaves a residual of order 1e-8.
  CHECK(relative_error(Vector<double>(spd * x), b) < 1e-6);
}

TEST_CASE("ObservationNormalizer standardizes with the running mean and variance, clipped at 10") {
  Rng rng(4);
  const Matrix<double> observations = (random_matrix(3, 200, rng).array().colwise() * Eigen::Array3d(1, 5, 0.1) +
                                       2.0).matrix();
  nn::ObservationNormalizer normalizer(3, true);
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    normalizer.update({observations.col(i).data(), 3});
  }
  const Vector<double> mean = observations.rowwise().mean();
  const Vector<double> variance = (observations.colwise() - mean).array().square().rowwise().mean();

  const Vector<double> probe{{2.5, -1.0, 2.01}};
  Vector<nn::Real> normalized;
  normalizer.normalize({probe.data(), 3}, normalized);
  const Vector<double> expected = (probe - mean).array() / (variance.array() + 1e-8).sqrt();
  CHECK(relative_error(Vector<double>(normalized.cast<double>()), expected) < 1e-6);

  const Vector<double> outlier{{1e6, -1e6, 2.0}};
  normalizer.normalize({outlier.data(), 3}, normalized);
  CHECK(normalized[0] == 10.0f);
  CHECK(normalized[1] == -10.0f);
}

TEST_CASE("ObservationNormalizer disabled is the identity") {
  nn::ObservationNormalizer normalizer(2, false);
  const std::vector<double> observation{123.0, -0.25};
  normalizer.update(observation);
  Vector<nn::Real> normalized;
  normalizer.normalize(observation, normalized);
  CHECK(normalized[0] == 123.0f);
  CHECK(normalized[1] == -0.25f);
}

TEST_CASE("Adam, normalizer and policy parameters survive a checkpoint round trip") {
  Rng rng(5);
  nn::GaussianPolicy<nn::Real> policy(small_shape(3), 2, rng);
  nn::Adam<nn::Real> adam(policy.parameters().size(), {});
  policy.parameters().gradients = random_vector(policy.parameters().size(), rng).cast<nn::Real>();
  adam.step(policy.parameters());
  nn::ObservationNormalizer normalizer(3, true);
  for (int i = 0; i < 10; ++i) normalizer.update(std::vector<double>{rng.normal(), 3 * rng.normal(), 1.0 + i});

  std::stringstream stream;
  safegym::harness::StateWriter writer(stream);
  harness::save_state(writer, adam);
  harness::save_state(writer, normalizer);
  harness::StateSaver saver(writer);
  nn::serialize_values(saver, policy.parameters().values, "policy parameters");

  Rng other_rng(6);
  nn::GaussianPolicy<nn::Real> restored_policy(small_shape(3), 2, other_rng);
  nn::Adam<nn::Real> restored_adam(policy.parameters().size(), {.learning_rate = 0.5});
  nn::ObservationNormalizer restored_normalizer(3, true);
  safegym::harness::StateReader reader(stream, "test stream");
  harness::load_state(reader, restored_adam);
  harness::load_state(reader, restored_normalizer);
  harness::StateLoader loader(reader);
  nn::serialize_values(loader, restored_policy.parameters().values, "policy parameters");

  CHECK(restored_policy.parameters().values == policy.parameters().values);
  CHECK(restored_adam.learning_rate() == adam.learning_rate());
  const std::vector<double> probe{0.3, -2.0, 4.0};
  Vector<nn::Real> expected, actual;
  normalizer.normalize(probe, expected);
  restored_normalizer.normalize(probe, actual);
  CHECK(actual == expected);
  // Same moments and step count: the next step is the same.
  restored_policy.parameters().gradients = policy.parameters().gradients;
  adam.step(policy.parameters());
  restored_adam.step(restored_policy.parameters());
  CHECK(restored_policy.parameters().values == policy.parameters().values);
}

TEST_CASE("Loading a checkpoint of another shape throws a runtime_error naming the mismatch") {
  std::stringstream stream;
  safegym::harness::StateWriter writer(stream);
  harness::save_state(writer, nn::Adam<nn::Real>(10, {}));

  safegym::harness::StateReader reader(stream, "test stream");
  nn::Adam<nn::Real> larger(11, {});
  CHECK_THROWS_AS(harness::load_state(reader, larger), std::runtime_error);

  std::stringstream values_only;
  safegym::harness::StateWriter values_writer(values_only);
  harness::StateSaver values_saver(values_writer);
  Vector<nn::Real> seven = Vector<nn::Real>::Zero(7);
  nn::serialize_values(values_saver, seven, "policy parameters");
  safegym::harness::StateReader values_reader(values_only, "test stream");
  harness::StateLoader values_loader(values_reader);
  Vector<nn::Real> wrong_size(8);
  CHECK_THROWS_WITH(nn::serialize_values(values_loader, wrong_size, "policy parameters"),
                    Catch::Contains("policy parameters") && Catch::Contains("7") && Catch::Contains("8"));

  std::stringstream adam_stream;
  safegym::harness::StateWriter adam_writer(adam_stream);
  harness::save_state(adam_writer, nn::Adam<nn::Real>(10, {}));
  safegym::harness::StateReader adam_reader(adam_stream, "test stream");
  CHECK_THROWS_WITH(harness::load_state(adam_reader, larger),
                    Catch::Contains("adam first moment") && Catch::Contains("10") && Catch::Contains("11"));
}

TEST_CASE("The seed fixes the initial parameters") {
  const auto initial_values = [](std::uint64_t seed) {
    Rng rng(seed);
    return nn::make_policy<nn::Real>(safegym::Box::uniform(2, -1, 1), small_shape(4), rng)->parameters().values;
  };
  CHECK(initial_values(7) == initial_values(7));
  CHECK(initial_values(7) != initial_values(8));
}

TEST_CASE("Orthogonal initialisation: W W' = gain^2 I for square layers") {
  Rng rng(8);
  const nn::Mlp<double> mlp({6, 6, 6}, nn::Activation::Tanh);
  Vector<double> values(mlp.parameter_count());
  mlp.initialize(values, rng, 0.5);
  // Layer 0 (hidden, gain sqrt 2) starts at 0; layer 1 (output, gain 0.5) after its 36 weights and 6 biases.
  const Eigen::Map<const Matrix<double>> hidden(values.data(), 6, 6);
  const Eigen::Map<const Matrix<double>> output(values.data() + 42, 6, 6);
  const Matrix<double> identity = Matrix<double>::Identity(6, 6);
  CHECK(relative_error(Matrix<double>(hidden * hidden.transpose()), Matrix<double>(2.0 * identity)) < 1e-12);
  CHECK(relative_error(Matrix<double>(output * output.transpose()), Matrix<double>(0.25 * identity)) < 1e-12);
  CHECK(values.segment(36, 6).norm() == 0.0);
}

TEST_CASE("ppo_update raises the log-probability of the advantaged action, within a few clip ranges") {
  PpoProblem problem(9);
  const RowVector<nn::Real> before = problem.batch.log_probs;
  const onpolicy::PpoSettings settings = small_ppo_settings();
  const onpolicy::PpoUpdateStats stats = problem.update(settings, 10);
  CHECK(stats.passes == settings.update_iters);
  const RowVector<nn::Real> after = problem.log_probs_of_batch_actions();

  double rise_of_favoured = 0;
  int favoured = 0;
  for (int i = 0; i < PpoProblem::kSamples; ++i) {
    if (problem.batch.actions(0, i) != 1.0f) continue;
    rise_of_favoured += after[i] - before[i];
    ++favoured;
  }
  REQUIRE(favoured > 0);
  CHECK(rise_of_favoured / favoured > 0.01);
  const RowVector<nn::Real> ratio = (after - before).array().exp().matrix();
  CHECK(ratio.maxCoeff() < 1 + 3 * settings.clip_ratio);
  CHECK(ratio.minCoeff() > 1 - 3 * settings.clip_ratio);
}

TEST_CASE("ppo_update stops after one pass when the KL target is tiny") {
  PpoProblem problem(9);
  onpolicy::PpoSettings settings = small_ppo_settings();
  settings.target_kl = 1e-12;
  const onpolicy::PpoUpdateStats stats = problem.update(settings, 10);
  CHECK(stats.passes == 1);
  CHECK(stats.final_kl > settings.target_kl);
}

TEST_CASE("ppo_update is deterministic given the seed") {
  PpoProblem first(9);
  PpoProblem second(9);
  const onpolicy::PpoUpdateStats a = first.update(small_ppo_settings(), 10);
  const onpolicy::PpoUpdateStats b = second.update(small_ppo_settings(), 10);
  CHECK(first.policy.parameters().values == second.policy.parameters().values);
  CHECK(first.reward_critic.parameters().values == second.reward_critic.parameters().values);
  CHECK(first.cost_critic.parameters().values == second.cost_critic.parameters().values);
  CHECK(a.final_kl == b.final_kl);
  CHECK(a.policy_loss == b.policy_loss);
}
