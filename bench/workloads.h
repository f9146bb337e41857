// Speed-measurement workloads over any registered env, shared by the Google Benchmark programs in bench/ and
// `safegym bench`, so both measure the same thing the same way (docs/performance.md). A workload prepares its
// inputs untimed in its constructor; run(n) is the part that is timed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <safegym/env.h>
#include <safegym/vector_env.h>

namespace safegym::bench {

// One env on one thread, over a fixed cycle of pre-sampled actions. Episode boundaries are recorded untimed
// first: the cycle's k-th episode starts with reset(seed + k), and the cycle ends with a reset, so every pass
// over it visits the same states. The env run and the physics run reset at exactly these steps, so the
// physics sees the states the env sees (up to what the task itself moves, e.g. a re-spawned goal).
class EnvWorkload {
 public:
  EnvWorkload(const std::string& id, std::uint64_t seed, std::size_t cycle_steps = 4096);

  // `steps` env.step() calls, with the recorded resets among them.
  void run_env(std::size_t steps);
  // `steps` env.step_physics_only() calls, with the same resets at the same steps.
  void run_physics(std::size_t steps);
  // `count` of the cycle's resets, one after another.
  void run_resets(std::size_t count);

  // Whether the env has separable physics (Env::step_physics_only returned true).
  bool has_physics() const { return has_physics_; }
  // Resets per step of run_env/run_physics: their time minus this many reset times is the step time.
  double resets_per_step() const { return static_cast<double>(reset_seeds_.size()) / cycle_steps_; }
  const Env& env() const { return *env_; }

 private:
  void run(std::size_t steps, bool physics_only);

  std::unique_ptr<Env> env_;
  std::size_t cycle_steps_;
  std::size_t action_size_;
  std::vector<double> actions_;             // cycle_steps x action_size
  std::vector<std::uint8_t> reset_after_;   // per step of the cycle: an episode ends there
  std::vector<std::uint64_t> reset_seeds_;  // the seeds of the resets, in cycle order
  std::uint64_t seed_;
  bool has_physics_ = false;
  std::size_t step_ = 0;  // position in the cycle
  std::size_t next_reset_ = 0;
};

// A VectorEnv stepped over a cycle of pre-sampled action batches: synchronous step() when
// options.batch_size is 0 or num_envs, else send()/recv() with every env in flight.
class VectorWorkload {
 public:
  VectorWorkload(const std::string& id, int num_envs, const VectorEnvOptions& options);
  // `batches` step() calls or recv()/send() cycles.
  void run(std::size_t batches);
  // Env steps per batch: num_envs, or batch_size when asynchronous.
  int env_steps_per_batch() const { return envs_.batch_size(); }

 private:
  VectorEnv envs_;
  bool asynchronous_;
  std::vector<std::vector<double>> actions_;  // each num_envs x act_dim
  std::vector<double> sent_actions_;          // batch_size x act_dim, gathered by env id
  std::size_t batch_ = 0;
};

// The same envs as VectorEnv(id, num_envs, {.seed = seed}) stepped by a plain loop over env.step() on one
// thread, with next-step autoreset done by hand and reward, cost and flags stored per env: the yardstick for
// VectorEnv's overhead.
class PlainLoopWorkload {
 public:
  PlainLoopWorkload(const std::string& id, int num_envs, std::uint64_t seed);
  void run(std::size_t batches);
  int env_steps_per_batch() const { return static_cast<int>(envs_.size()); }

 private:
  std::vector<std::unique_ptr<Env>> envs_;
  std::size_t act_dim_;
  std::vector<std::vector<double>> actions_;
  std::vector<double> reward_, cost_;
  std::vector<std::uint8_t> terminated_, truncated_;
  std::size_t batch_ = 0;
};

// Heap bytes one instance of `id` holds after make() and reset(): the growth of the heap in use
// (common/heap_in_use.h) over `count` live instances, divided by count.
double heap_bytes_per_env(const std::string& id, int count = 16);

// Calls run(n) with growing n until at least `seconds` of wall time are spent in one call (after one warm-up
// call) and returns units per second of that call, where run(n) does n * units_per_call units of work.
double measure_rate(const std::function<void(std::size_t)>& run, double units_per_call, double seconds);

// Calls measure_rate `repetitions` times and returns the median.
double median_rate(const std::function<void(std::size_t)>& run, double units_per_call, double seconds,
                   int repetitions);

}  // namespace safegym::bench
