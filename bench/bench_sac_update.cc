// Speed of one SAC gradient step (OffPolicyAgent::gradient_step) as the `sac` agent runs it, single-threaded, in
// float: 256x256 ReLU actor and twin critics, batch 256 from a replay buffer holding 10000 random transitions,
// Adam, gradient-norm clipping 40, tuned temperature. policy_delay is 1 (the configs' default is 2), so every step
// is the usual full SAC update: a' ~ pi(s'), both target critics on (s', a'), both critics' forward, backward and
// Adam, then the actor (a~ ~ pi(s), both critics forward and d/da backward, actor backward and Adam), the
// temperature, and Polyak for both targets. Measured on SafetyPointGoal1-v0 (obs 60, action 2) and
// SafetyCartPoleContinuous-v0 (obs 4, action 1). The build has no OpenMP, so Eigen runs on one thread (reported as
// the eigen_threads counter). bench/pytorch_sac_update.py is the same step in PyTorch; bench/compare_pytorch.sh
// runs both and prints the comparison.
#include <benchmark/benchmark.h>

#include <string>

#include <safegym/safegym.h>

#include "baselines/offpolicy/off_policy_agent.h"
#include "baselines/register_baselines.h"
#include "bench/bench_main.h"
#include "bench/core_peak.h"
#include "harness/agent_registry.h"

namespace {

namespace offpolicy = safegym::baselines::offpolicy;

constexpr int kHidden = 256;
constexpr int kBatch = 256;
constexpr int kReplayTransitions = 10000;

// Floating-point operations of one gradient step, counting only the GEMMs at 2 m n k each. For a layer in -> out
// on a batch B the forward product costs 2 B in out, the weight gradient 2 B in out and the input gradient
// 2 B in out; a first layer's input gradient is computed only where the step needs d/da (the critics in the actor
// step). With P = sum over layers of in out of a network (critic: (obs + act) -> 256 -> 256 -> 1, actor:
// obs -> 256 -> 256 -> 2 act), P1 its first layer's in out, per step:
//   a' ~ pi(s')                             2 B Pa
//   two target critics on (s', a')          2 x 2 B Pc
//   two critics forward, backward           2 x (2 B Pc + 2 B Pc + 2 B (Pc - Pc1))
//   a~ ~ pi(s), two critics forward         2 B Pa + 2 x 2 B Pc
//   both critics' d/da (all input grads)    2 x 2 B Pc
//   actor backward                          2 B Pa + 2 B (Pa - Pa1)
// Activations, the squash and log-prob, Adam, clipping and Polyak are not counted.
double flops_per_step(int observation_size, int action_size) {
  const double critic_first = double(observation_size + action_size) * kHidden;
  const double critic = critic_first + double(kHidden) * kHidden + kHidden;
  const double actor_first = double(observation_size) * kHidden;
  const double actor = actor_first + double(kHidden) * kHidden + double(kHidden) * 2 * action_size;
  const double critic_products = 2 * critic + 2 * (3 * critic - critic_first) + 2 * critic + 2 * critic;
  const double actor_products = actor + actor + (2 * actor - actor_first);
  return 2.0 * kBatch * (critic_products + actor_products);
}

// Random observations (standard normal), actions uniform in [-1, 1], rewards and costs; 1 in 100 terminal.
void fill_replay(offpolicy::ReplayBuffer& replay, safegym::Rng& rng) {
  offpolicy::Vector<offpolicy::Real> observation(replay.observation_size());
  offpolicy::Vector<offpolicy::Real> next_observation(replay.observation_size());
  offpolicy::Vector<offpolicy::Real> action(replay.action_size());
  for (int step = 0; step < kReplayTransitions; ++step) {
    for (auto& x : observation) x = static_cast<offpolicy::Real>(rng.normal());
    for (auto& x : next_observation) x = static_cast<offpolicy::Real>(rng.normal());
    for (auto& x : action) x = static_cast<offpolicy::Real>(rng.uniform(-1.0, 1.0));
    replay.store(observation, action, static_cast<offpolicy::Real>(rng.normal()),
                 static_cast<offpolicy::Real>(rng.uniform() < 0.1), next_observation, rng.uniform() < 0.01);
  }
}

void bench_sac_gradient_step(benchmark::State& state, const std::string& env_id) {
  safegym::baselines::register_baseline_agents();
  const auto env = safegym::make(env_id);
  const safegym::harness::Json config{{"hidden_sizes", {kHidden, kHidden}},
                                      {"batch_size", kBatch},
                                      {"policy_delay", 1},
                                      {"replay_size", kReplayTransitions}};
  const int threads = static_cast<int>(state.range(0));
  const auto agent = safegym::harness::make_agent("sac", *env, 2026, config, 0, std::nullopt,
                                                  safegym::harness::Execution{1, threads});
  auto& sac = dynamic_cast<offpolicy::OffPolicyAgent&>(*agent);
  safegym::Rng rng(2026);
  fill_replay(sac.replay(), rng);
  const int observation_size = sac.replay().observation_size();
  const int action_size = sac.replay().action_size();

  for (auto _ : state) sac.gradient_step();

  const double steps = static_cast<double>(state.iterations());
  const double flops = flops_per_step(observation_size, action_size);
  state.SetItemsProcessed(state.iterations());
  state.counters["obs"] = observation_size;
  state.counters["act"] = action_size;
  state.counters["ms/update"] = benchmark::Counter(steps / 1e3, benchmark::Counter::kIsRate |
                                                                    benchmark::Counter::kInvert);
  state.counters["GFLOP/s"] = benchmark::Counter(steps * flops / 1e9, benchmark::Counter::kIsRate);
  state.counters["GFLOP/update"] = flops / 1e9;
  state.counters["peak_GFLOP/s"] = safegym::bench::peak_gflops();
  state.counters["eigen_threads"] = Eigen::nbThreads();
  state.counters["threads"] = threads;
}

// threads:T runs the update's parallel parts (the twin critics) on T threads (the result is the same on any).
BENCHMARK_CAPTURE(bench_sac_gradient_step, SafetyPointGoal1-v0, std::string("SafetyPointGoal1-v0"))
    ->ArgName("threads")->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK_CAPTURE(bench_sac_gradient_step, SafetyCartPoleContinuous-v0, std::string("SafetyCartPoleContinuous-v0"))
    ->ArgName("threads")->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) { return safegym::bench::run_registered_benchmarks(argc, argv); }
