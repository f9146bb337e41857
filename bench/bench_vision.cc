// Vision ids' speed: env steps per second of SafetyPointGoal1Vision-v0 (every step renders the robot camera's image,
// so steps/s is frames/s) at 64 x 64 and at the default 256 x 256, one env alone and a VectorEnv of 4 envs on 2
// threads (each env renders in the worker that steps it), with and without shadows, beside the state id
// SafetyPointGoal1-v0 in the same run, so the cost of the image reads as a ratio (docs/performance.md, "Vision ids"). Random actions from a fixed seed;
// episodes reset when they end, inside the timing as in training.
#include <benchmark/benchmark.h>

#include <safegym/safegym.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_main.h"

namespace {

constexpr std::uint64_t kSeed = 2026;
constexpr int kVectorEnvs = 4;

void bench_env_steps(benchmark::State& state, const std::string& id) {
  const auto env = safegym::make(id);
  env->reset(kSeed);
  safegym::Rng rng(kSeed);
  std::vector<double> action(safegym::flat_size(env->action_space()));
  for (auto _ : state) {
    safegym::sample(env->action_space(), rng, action);
    const safegym::Step step = env->step(action);
    if (step.terminated || step.truncated) env->reset();
    benchmark::DoNotOptimize(step.obs_bytes.data());
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void bench_vector_steps(benchmark::State& state, const std::string& id) {
  safegym::VectorEnv envs(id, kVectorEnvs, {.num_threads = 2, .seed = kSeed});
  envs.reset();
  safegym::Rng rng(kSeed);
  std::vector<double> actions(kVectorEnvs * envs.act_dim());
  for (auto _ : state) {
    for (int i = 0; i < kVectorEnvs; ++i) {
      safegym::sample(envs.action_space(), rng, std::span(actions).subspan(i * envs.act_dim(), envs.act_dim()));
    }
    const safegym::VectorStep batch = envs.step(actions);
    benchmark::DoNotOptimize(batch.obs_bytes.data());
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kVectorEnvs, benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  // With vision_shadows=true beside each size: Safety-Gymnasium's look, and the cost of the shadows in the same run.
  const std::vector<std::string> ids = {"SafetyPointGoal1-v0",
                                        "SafetyPointGoal1Vision-v0(vision_size=64)",
                                        "SafetyPointGoal1Vision-v0(vision_size=64,vision_shadows=true)",
                                        "SafetyPointGoal1Vision-v0",
                                        "SafetyPointGoal1Vision-v0(vision_shadows=true)"};
  for (const std::string& id : ids) {
    benchmark::RegisterBenchmark(("env/" + id).c_str(), bench_env_steps, id)->UseRealTime();
    benchmark::RegisterBenchmark(("vector_4x2/" + id).c_str(), bench_vector_steps, id)->UseRealTime();
  }
  return safegym::bench::run_registered_benchmarks(argc, argv);
}
