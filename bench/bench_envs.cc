// Speed of every registered env, one env on one thread (bench/workloads.h): env steps/s over a cycle
// of pre-sampled actions with its recorded resets, the same cycle through Env::step_physics_only (the env's raw
// physics, for envs that have it), the reset time, and heap bytes per instance. bench/benchmark_table.py turns
// the JSON result into the table of docs/performance.md. Benchmarks are registered from the registry at
// start-up, so a new env is measured without an edit here.
#include <benchmark/benchmark.h>

#include <safegym/safegym.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "bench/bench_main.h"
#include "bench/workloads.h"

namespace {

constexpr std::uint64_t kSeed = 2026;
// Steps per call into the workload, so the call costs nothing against the steps.
constexpr benchmark::IterationCount kStepsPerCall = 256;

benchmark::Counter rate(double count) { return benchmark::Counter(count, benchmark::Counter::kIsRate); }

enum class Kind { Step, Physics, Reset };

// One workload per (benchmark, env), built on first use and kept for the repetitions: recording the episode
// boundaries of a slow env takes seconds. Each run continues the cycle where the last one stopped.
safegym::bench::EnvWorkload& workload_for(Kind kind, const std::string& id) {
  static std::map<std::pair<Kind, std::string>, std::unique_ptr<safegym::bench::EnvWorkload>> workloads;
  auto& workload = workloads[{kind, id}];
  if (!workload) workload = std::make_unique<safegym::bench::EnvWorkload>(id, kSeed);
  return *workload;
}

// One iteration is one env step; resets_per_step lets the table subtract the resets from the physics time.
void bench_env_step(benchmark::State& state, const std::string& id) {
  safegym::bench::EnvWorkload& workload = workload_for(Kind::Step, id);
  while (state.KeepRunningBatch(kStepsPerCall)) workload.run_env(kStepsPerCall);
  state.counters["env_steps/s"] = rate(static_cast<double>(state.iterations()));
  state.counters["resets_per_step"] = workload.resets_per_step();
}

void bench_physics(benchmark::State& state, const std::string& id) {
  safegym::bench::EnvWorkload& workload = workload_for(Kind::Physics, id);
  while (state.KeepRunningBatch(kStepsPerCall)) workload.run_physics(kStepsPerCall);
  state.counters["physics_steps/s"] = rate(static_cast<double>(state.iterations()));
  state.counters["resets_per_step"] = workload.resets_per_step();
}

void bench_env_reset(benchmark::State& state, const std::string& id) {
  safegym::bench::EnvWorkload& workload = workload_for(Kind::Reset, id);
  while (state.KeepRunningBatch(kStepsPerCall)) workload.run_resets(kStepsPerCall);
  state.counters["resets/s"] = rate(static_cast<double>(state.iterations()));
}

void bench_memory(benchmark::State& state, const std::string& id) {
  double bytes = 0;
  for (auto _ : state) bytes = safegym::bench::heap_bytes_per_env(id);
  state.counters["heap_bytes_per_env"] = bytes;
}

}  // namespace

int main(int argc, char** argv) {
  for (const std::string& id : safegym::list_envs()) {
    benchmark::RegisterBenchmark(("env_step/" + id).c_str(), bench_env_step, id);
    benchmark::RegisterBenchmark(("env_reset/" + id).c_str(), bench_env_reset, id);
    benchmark::RegisterBenchmark(("memory/" + id).c_str(), bench_memory, id)->Iterations(1);
    if (safegym::bench::EnvWorkload(id, kSeed, 1).has_physics()) {
      benchmark::RegisterBenchmark(("physics/" + id).c_str(), bench_physics, id);
    }
  }
  return safegym::bench::run_registered_benchmarks(argc, argv);
}
