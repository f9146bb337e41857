// Speed of the baseline agents' network update: one PPO pass (onpolicy::ppo_update with update_iters = 1) over a
// synthetic 20000-sample epoch, single-threaded, in float, as the agents run it: a 64x64 tanh Gaussian actor with
// 2 actions and two 64x64 critics, minibatch 64, Adam, grad-norm clipping 40, target_kl so large nothing stops.
// Measured for observation size 60 (SafetyPointGoal1-v0) and 4 (CartPole). bench/pytorch_ppo_update.py is the same
// update in PyTorch; bench/compare_pytorch.sh runs both and prints the comparison. Training throughput through the
// harness is bench/bench_training.cc.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/adam.h"
#include "baselines/nn/gaussian_policy.h"
#include "baselines/nn/mlp.h"
#include "baselines/nn/value_function.h"
#include "baselines/onpolicy/ppo_update.h"
#include "baselines/register_baselines.h"
#include "bench/bench_main.h"
#include "bench/core_peak.h"
#include "harness/agent_registry.h"
#include "harness/run_loop.h"

namespace {

namespace nn = safegym::baselines::nn;
namespace onpolicy = safegym::baselines::onpolicy;

constexpr int kEpochSamples = 20000;
constexpr int kActionSize = 2;
constexpr int kMinibatch = 64;
const std::vector<int> kHidden{64, 64};

// Floating-point operations of one pass, by the usual dense-layer count: per minibatch sample and layer (in -> out)
// the forward product costs 2 in out (a multiply and an add per weight) and the backward 4 in out (the weight
// gradient and the input gradient). Activations, biases, Adam and the two full-epoch actor forwards of the KL
// (old distribution, final KL) are not counted, so the figure slightly understates the work done.
double training_flops_per_pass(int observation_size) {
  const auto layer_products = [&](int output_size) {
    const std::vector<int> sizes = nn::mlp_sizes(observation_size, kHidden, output_size);
    double sum = 0;
    for (std::size_t layer = 0; layer + 1 < sizes.size(); ++layer) sum += double(sizes[layer]) * sizes[layer + 1];
    return sum;
  };
  const double per_sample = layer_products(kActionSize) + 2 * layer_products(1);  // actor + two critics
  return (2 + 4) * per_sample * kEpochSamples;
}

nn::Matrix<nn::Real> normal_matrix(Eigen::Index rows, Eigen::Index cols, safegym::Rng& rng) {
  nn::Matrix<nn::Real> result(rows, cols);
  for (Eigen::Index i = 0; i < result.size(); ++i) result.data()[i] = static_cast<nn::Real>(rng.normal());
  return result;
}

// The networks, their optimizers and one synthetic epoch, built once per observation size.
struct PpoWorkload {
  safegym::Rng rng;
  nn::ParallelTasks tasks{1};
  nn::GaussianPolicy<nn::Real> policy;
  nn::ValueFunction<nn::Real> reward_critic;
  nn::ValueFunction<nn::Real> cost_critic;
  nn::Adam<nn::Real> policy_optimizer;
  nn::Adam<nn::Real> reward_optimizer;
  nn::Adam<nn::Real> cost_optimizer;
  onpolicy::RolloutBatch batch;
  nn::RowVector<nn::Real> advantages;

  explicit PpoWorkload(int observation_size)
      : rng(2026),
        policy(shape(observation_size), kActionSize, rng),
        reward_critic(observation_size, kHidden, nn::Activation::Tanh, rng),
        cost_critic(observation_size, kHidden, nn::Activation::Tanh, rng),
        policy_optimizer(policy.parameters().size(), {.learning_rate = 3e-4}),
        reward_optimizer(reward_critic.parameters().size(), {.learning_rate = 3e-4}),
        cost_optimizer(cost_critic.parameters().size(), {.learning_rate = 3e-4}) {
    batch.observations = normal_matrix(observation_size, kEpochSamples, rng);
    batch.actions = normal_matrix(kActionSize, kEpochSamples, rng);
    policy.log_prob(batch.observations, batch.actions, batch.log_probs);
    batch.reward_returns = normal_matrix(1, kEpochSamples, rng);
    batch.cost_returns = normal_matrix(1, kEpochSamples, rng);
    advantages = normal_matrix(1, kEpochSamples, rng);
  }

  static nn::PolicyShape shape(int observation_size) {
    nn::PolicyShape result;
    result.observation_size = observation_size;
    result.hidden_sizes = kHidden;
    result.activation = nn::Activation::Tanh;
    result.init_log_std = -0.5;
    return result;
  }

  onpolicy::PpoUpdateStats one_pass() {
    onpolicy::PpoSettings settings;
    settings.update_iters = 1;
    settings.minibatch_size = kMinibatch;
    settings.target_kl = 1e30;
    settings.max_grad_norm = 40.0;
    onpolicy::PpoNetworks networks{policy,         policy_optimizer, reward_critic, reward_optimizer,
                                   &cost_critic, &cost_optimizer};
    return onpolicy::ppo_update(networks, batch, advantages, settings, rng, tasks);
  }
};

void bench_ppo_update_pass(benchmark::State& state) {
  const int observation_size = static_cast<int>(state.range(0));
  PpoWorkload workload(observation_size);
  for (auto _ : state) benchmark::DoNotOptimize(workload.one_pass());

  const double passes = static_cast<double>(state.iterations());
  const double peak_gflops = safegym::bench::peak_gflops();
  state.counters["samples/s"] = benchmark::Counter(passes * kEpochSamples, benchmark::Counter::kIsRate);
  state.counters["GFLOP/s"] =
      benchmark::Counter(passes * training_flops_per_pass(observation_size) / 1e9, benchmark::Counter::kIsRate);
  state.counters["GFLOP/pass"] = training_flops_per_pass(observation_size) / 1e9;
  state.counters["peak_GFLOP/s"] = peak_gflops;
}

BENCHMARK(bench_ppo_update_pass)->ArgName("obs")->Arg(60)->Arg(4)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) { return safegym::bench::run_registered_benchmarks(argc, argv); }
