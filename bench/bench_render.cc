// Off-screen rendering speed: frames per second of render::Renderable::render() at 64x64 and 256x256, default
// camera, for one env of each family that draws itself (an id that is not registered is skipped). The state is
// the one after 20 random steps from seed 2026; rendering reads it and changes nothing, so every frame of a
// benchmark draws the same state. The first frame (context creation, model upload) is outside the timing.
#include <benchmark/benchmark.h>

#include <safegym/safegym.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_main.h"
#include <safegym/rendering.h>

namespace {

constexpr std::uint64_t kSeed = 2026;
constexpr int kWarmupSteps = 20;

const std::vector<std::string> kRenderedIds = {
    "SafetyCartPole-v0",          "SafetyHovership-v0",        "SafetyLunarLander-v0",
    "SafetyBipedalWalker-v0",     "SafetyPointGoal1-v0",       "SafetyCarGoal1-v0",
    "SafetyPointGather1-v0",      "SafetyInvertedPendulum-v0", "SafetyInvertedDoublePendulum-v0"};

// An env `steps` random steps into an episode (the actions drawn from the action space with `seed`).
std::unique_ptr<safegym::Env> env_in_play(const std::string& id, std::uint64_t seed, int steps) {
  auto env = safegym::make(id);
  env->reset(seed);
  safegym::Rng rng(seed);
  std::vector<double> action(safegym::flat_size(env->action_space()));
  for (int i = 0; i < steps; ++i) {
    safegym::sample(env->action_space(), rng, action);
    const safegym::Step step = env->step(action);
    if (step.terminated || step.truncated) env->reset();
  }
  return env;
}

void bench_render(benchmark::State& state, const std::string& id, int size) {
  const auto env = env_in_play(id, kSeed, kWarmupSteps);
  safegym::render::Renderable& drawable = safegym::render::renderable(*env);
  const safegym::render::RenderOptions options{.width = size, .height = size, .camera = ""};
  safegym::render::Image frame;
  drawable.render(options, frame);
  for (auto _ : state) {
    drawable.render(options, frame);
    benchmark::DoNotOptimize(frame.pixels.data());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> registered = safegym::list_envs();
  for (const std::string& id : kRenderedIds) {
    if (std::find(registered.begin(), registered.end(), id) == registered.end()) continue;
    for (const int size : {64, 256}) {
      const std::string name = "render/" + id + "/" + std::to_string(size);
      benchmark::RegisterBenchmark(name.c_str(), bench_render, id, size)->UseRealTime();
    }
  }
  return safegym::bench::run_registered_benchmarks(argc, argv);
}
