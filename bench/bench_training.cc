// Training throughput through the harness, as `safegym train --num-envs N --threads T` runs it, on
// SafetyPointGoal1-v0, in env steps per wall-clock second, against the raw throughput of the same envs in a
// VectorEnv stepping fixed actions (no agent) measured in the same run. One agent per family: PPO-Lagrangian and CPO
// with OmniSafe's defaults (baselines/configs/: 20000-step epochs; PPO 40 passes of 64-sample minibatches; 64x64
// networks), and SAC-Lagrangian with its defaults (256x256, batch 256, one gradient step per env step) but a warm-up
// of 1000 steps so that 3800 of its 4800 steps update. Each training benchmark reports the share of its time in env
// stepping, acting, observing (storing and every update) and evaluating; bench/training_table.py prints the table
// with each run's ratio to the raw 2-thread figure.
//
//   build/bench/bench_training --benchmark_out=training.json --benchmark_out_format=json
//   bench/training_table.py training.json
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "baselines/register_baselines.h"
#include "bench/bench_main.h"
#include "harness/agent_registry.h"
#include "harness/run_loop.h"
#include "harness/training_session.h"

namespace {

const std::string kEnv = "SafetyPointGoal1-v0";
// On-policy: two epochs of 20000 steps, so every measurement includes two full updates.
constexpr long long kOnPolicySteps = 40000;
constexpr long long kOffPolicySteps = 4800;  // a multiple of 16
constexpr int kRawSteps = 2000;  // vector steps per raw iteration

// Raw: the envs alone, zero actions, next-step autoreset; what training can at best reach with this VectorEnv.
void bench_raw_vector(benchmark::State& state) {
  const int num_envs = static_cast<int>(state.range(0));
  safegym::VectorEnvOptions options;
  options.num_threads = static_cast<int>(state.range(1));
  safegym::VectorEnv envs(kEnv, num_envs, options);
  envs.reset();
  const std::vector<double> actions(envs.act_dim() * static_cast<std::size_t>(num_envs), 0.0);
  for (auto _ : state) {
    for (int step = 0; step < kRawSteps; ++step) benchmark::DoNotOptimize(envs.step(actions).reward.data());
  }
  state.counters["env_steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kRawSteps * num_envs, benchmark::Counter::kIsRate);
}

void bench_training(benchmark::State& state, const std::string& algorithm, long long steps,
                    const safegym::harness::Json& config) {
  safegym::baselines::register_baseline_agents();
  const int num_envs = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto env = safegym::make(kEnv);
  // One evaluation episode at the start and at the end, as short as the protocol allows.
  const safegym::harness::Protocol protocol{steps, steps, 1, env->spec().cost_limit, num_envs};
  safegym::harness::SessionTiming timing;
  for (auto _ : state) {
    const auto agent = safegym::harness::make_agent(algorithm, *env, 0, config, steps, std::nullopt,
                                                    safegym::harness::Execution{num_envs, threads});
    safegym::harness::TrainingSession session(*agent, kEnv, 0, protocol, threads);
    session.run_until(steps);
    timing = session.timing();
  }
  state.counters["env_steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * steps), benchmark::Counter::kIsRate);
  const double total = timing.env + timing.acting + timing.observing + timing.evaluating;
  state.counters["env_share"] = timing.env / total;
  state.counters["act_share"] = timing.acting / total;
  state.counters["update_share"] = timing.observing / total;
  state.counters["eval_share"] = timing.evaluating / total;
}

BENCHMARK(bench_raw_vector)
    ->ArgNames({"num_envs", "threads"})
    ->Args({16, 1})
    ->Args({16, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK_CAPTURE(bench_training, ppo_lag, std::string("ppo_lag"), kOnPolicySteps, safegym::harness::Json::object())
    ->ArgNames({"num_envs", "threads"})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({8, 1})
    ->Args({8, 2})
    ->Args({16, 1})
    ->Args({16, 2})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(bench_training, cpo, std::string("cpo"), kOnPolicySteps, safegym::harness::Json::object())
    ->ArgNames({"num_envs", "threads"})
    ->Args({1, 1})
    ->Args({16, 2})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(bench_training, sac_lag, std::string("sac_lag"), kOffPolicySteps,
                  safegym::harness::Json{{"start_steps", 1000}, {"update_after", 1000}})
    ->ArgNames({"num_envs", "threads"})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({16, 2})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

int main(int argc, char** argv) { return safegym::bench::run_registered_benchmarks(argc, argv); }
