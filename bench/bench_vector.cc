// VectorEnv throughput (bench/workloads.h): env steps per wall-clock second of synchronous step()
// and asynchronous send()/recv() (batch = num_envs / 2, every env in flight) on 1 and 2 threads, and of a plain
// loop over env.step() of the same envs on one thread. bench/benchmark_table.py prints the scaling table.
#include <benchmark/benchmark.h>

#include <safegym/safegym.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench_main.h"
#include "bench/workloads.h"

namespace {

constexpr std::uint64_t kSeed = 2026;

// The targets (2 threads >= 1.8 x 1 thread; 1 thread within 5 % of a plain loop) are stated for these
// sizes; an id that is not registered is skipped.
const std::vector<std::pair<std::string, int>> kVectorCases = {
    {"SafetyCartPole-v0", 4096}, {"SafetyHovership-v0", 256}, {"SafetyPointGoal1-v0", 64}};

void count_env_steps(benchmark::State& state, int steps_per_batch) {
  state.counters["env_steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * steps_per_batch, benchmark::Counter::kIsRate);
}

void bench_vector(benchmark::State& state, const std::string& id, int num_envs, int threads, bool asynchronous) {
  safegym::bench::VectorWorkload workload(
      id, num_envs, {.num_threads = threads, .seed = kSeed, .batch_size = asynchronous ? num_envs / 2 : 0});
  for (auto _ : state) workload.run(1);
  count_env_steps(state, workload.env_steps_per_batch());
}

void bench_plain_loop(benchmark::State& state, const std::string& id, int num_envs) {
  safegym::bench::PlainLoopWorkload workload(id, num_envs, kSeed);
  for (auto _ : state) workload.run(1);
  count_env_steps(state, workload.env_steps_per_batch());
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> ids = safegym::list_envs();
  for (const auto& [id, num_envs] : kVectorCases) {
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) continue;
    const std::string suffix = id + "/" + std::to_string(num_envs);
    benchmark::RegisterBenchmark(("plain_loop/" + suffix).c_str(), bench_plain_loop, id, num_envs)->UseRealTime();
    for (const int threads : {1, 2}) {
      for (const bool asynchronous : {false, true}) {
        const std::string name = (asynchronous ? "vector_async/" : "vector_sync/") + suffix + "/threads:" +
                                 std::to_string(threads);
        benchmark::RegisterBenchmark(name.c_str(), bench_vector, id, num_envs, threads, asynchronous)->UseRealTime();
      }
    }
  }
  return safegym::bench::run_registered_benchmarks(argc, argv);
}
