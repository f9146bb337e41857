// Speed of every registered env, one env on one thread: steps per second of random play and the cost of a
// reset. For models whose dynamics are callable alone, the raw physics of the same model is measured in the
// same run, so an env's overhead reads as the ratio of env steps/s to physics steps/s
// (bench/run_benchmarks.sh prints that table). Benchmarks are registered from the registry at start-up, so
// a new env is measured without an edit here.
#include <benchmark/benchmark.h>

#include <safegym/safegym.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "environments/classic/cartpole/cartpole.h"
#include "environments/classic/hovership/hovership_dynamics.h"

namespace {

constexpr std::uint64_t kSeed = 2026;
// Pre-sampled inputs are replayed cyclically: 4096 steps span many episodes and stay in cache.
constexpr std::size_t kBufferSteps = 4096;
// Start states for the raw-physics loops, drawn by the env's own reset.
constexpr std::size_t kStartStates = 64;

benchmark::Counter rate(benchmark::IterationCount count) {
  return benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsRate);
}

// Random play: actions are sampled before timing, and an episode that ends is reset inside the timed loop,
// as it would be for an agent (for short episodes the reset is a real part of the cost).
void bench_env_step(benchmark::State& state, const std::string& id) {
  auto env = safegym::make(id);
  const std::size_t action_size = safegym::flat_size(env->action_space());
  std::vector<double> actions(kBufferSteps * action_size);
  safegym::Rng rng(kSeed);
  for (std::size_t t = 0; t < kBufferSteps; ++t) {
    safegym::sample(env->action_space(), rng, std::span(actions).subspan(t * action_size, action_size));
  }
  const std::span<const double> action_buffer(actions);

  env->reset(kSeed);
  std::size_t t = 0;
  benchmark::IterationCount episodes = 0;
  for (auto _ : state) {
    safegym::Step step = env->step(action_buffer.subspan(t * action_size, action_size));
    benchmark::DoNotOptimize(step);
    if (step.terminated || step.truncated) {
      safegym::Reset reset = env->reset();
      benchmark::DoNotOptimize(reset);
      ++episodes;
    }
    t = (t + 1) % kBufferSteps;
  }
  state.counters["env_steps/s"] = rate(state.iterations());
  state.counters["episodes/s"] = rate(episodes);
}

// reset() alone, continuing the env's random stream as an agent's next episode would.
void bench_env_reset(benchmark::State& state, const std::string& id) {
  auto env = safegym::make(id);
  env->reset(kSeed);
  for (auto _ : state) {
    safegym::Reset reset = env->reset();
    benchmark::DoNotOptimize(reset);
  }
  state.counters["resets/s"] = rate(state.iterations());
}

// A classic model's transition function, called directly. Its inputs are sampled from the model's own input
// range (the env maps actions onto that range).
struct CartPolePhysics {
  using State = safegym::CartPole::State;
  static constexpr double kMaxForce = 10.0;  // newtons; the env's actions push with at most this force

  static State from_observation(std::span<const double> obs) { return {obs[0], obs[1], obs[2], obs[3]}; }
  static double sample_input(safegym::Rng& rng) { return rng.uniform(-kMaxForce, kMaxForce); }
  static State transition(const State& s, double force) { return safegym::CartPole::integrate(s, force); }
  static bool inside(const State& s, const safegym::Box& box) {  // the velocities are unbounded
    return s.x >= box.low[0] && s.x <= box.high[0] && s.theta >= box.low[2] && s.theta <= box.high[2];
  }
};

struct HovershipPhysics {
  using State = double;  // altitude

  static State from_observation(std::span<const double> obs) { return obs[0]; }
  static double sample_input(safegym::Rng& rng) { return rng.uniform(0.0, safegym::hovership::kMaxThrust); }
  static State transition(State altitude, double thrust) { return safegym::hovership::transition(altitude, thrust); }
  static bool inside(State altitude, const safegym::Box& box) {
    return altitude >= box.low[0] && altitude <= box.high[0];
  }
};

// The raw physics of the env's model: transitions chained over pre-sampled inputs, with nothing else of the
// env (no validation, observation, reward, cost or bookkeeping). The state restarts from the next start state
// after the env's time limit or once it leaves the env's observation box, where the env would already have
// ended the episode: the physics visit the states the env's episodes visit (the cost of tanh, sin and cos
// depends on them).
template <typename Physics>
void bench_physics(benchmark::State& state, const std::string& id) {
  auto env = safegym::make(id);
  const auto& observation_box = std::get<safegym::Box>(env->observation_space());
  std::vector<typename Physics::State> starts;
  env->reset(kSeed);
  for (std::size_t i = 0; i < kStartStates; ++i) starts.push_back(Physics::from_observation(env->reset().obs));
  std::vector<double> inputs(kBufferSteps);
  safegym::Rng rng(kSeed);
  for (double& input : inputs) input = Physics::sample_input(rng);

  const int time_limit = env->spec().max_episode_steps;
  typename Physics::State physics_state = starts[0];
  int episode_steps = 0;
  std::size_t t = 0;
  benchmark::IterationCount episodes = 0;
  for (auto _ : state) {
    physics_state = Physics::transition(physics_state, inputs[t]);
    benchmark::DoNotOptimize(physics_state);
    if (++episode_steps == time_limit || !Physics::inside(physics_state, observation_box)) {
      ++episodes;
      episode_steps = 0;
      physics_state = starts[episodes % kStartStates];
    }
    t = (t + 1) % kBufferSteps;
  }
  state.counters["physics_steps/s"] = rate(state.iterations());
  state.counters["episodes/s"] = rate(episodes);
}

using PhysicsBenchmark = void (*)(benchmark::State&, const std::string&);

// The envs whose raw physics is measured beside them. MuJoCo envs will join with their compiled model
// (substeps x mj_step + mj_forward).
const std::vector<std::pair<std::string, PhysicsBenchmark>> kRawPhysics = {
    {"SafetyCartPole-v0", bench_physics<CartPolePhysics>},
    {"SafetyCartPoleContinuous-v0", bench_physics<CartPolePhysics>},
    {"SafetyHovership-v0", bench_physics<HovershipPhysics>},
};

}  // namespace

int main(int argc, char** argv) {
  for (const std::string& id : safegym::list_envs()) {
    benchmark::RegisterBenchmark(("env_step/" + id).c_str(), bench_env_step, id);
    benchmark::RegisterBenchmark(("env_reset/" + id).c_str(), bench_env_reset, id);
  }
  for (const auto& [id, physics] : kRawPhysics) benchmark::RegisterBenchmark(("physics/" + id).c_str(), physics, id);
  benchmark::AddCustomContext("safegym_compiler", SAFEGYM_COMPILER);
  benchmark::AddCustomContext("safegym_build_type", SAFEGYM_BUILD_TYPE);

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
