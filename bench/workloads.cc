#include "bench/workloads.h"

#include <algorithm>
#include <chrono>
#include <span>

#include <safegym/registry.h>
#include <safegym/rng.h>
#include <safegym/space.h>

#include "common/heap_in_use.h"

namespace safegym::bench {
namespace {

// Enough batches that the actions do not repeat within a few steps, few enough to stay in cache.
constexpr std::size_t kActionBatches = 8;

std::vector<std::vector<double>> sampled_batches(const Space& space, int num_envs, std::uint64_t seed) {
  const std::size_t act_dim = flat_size(space);
  Rng rng(seed);
  std::vector<std::vector<double>> batches(kActionBatches, std::vector<double>(num_envs * act_dim));
  for (auto& batch : batches) {
    for (int i = 0; i < num_envs; ++i) sample(space, rng, std::span(batch).subspan(i * act_dim, act_dim));
  }
  return batches;
}

// Keeps the compiler from dropping work whose result is unused.
template <typename T>
void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

}  // namespace

EnvWorkload::EnvWorkload(const std::string& id, std::uint64_t seed, std::size_t cycle_steps)
    : env_(make(id)), cycle_steps_(cycle_steps), action_size_(flat_size(env_->action_space())), seed_(seed) {
  actions_.resize(cycle_steps_ * action_size_);
  Rng rng(seed);
  for (std::size_t t = 0; t < cycle_steps_; ++t) {
    sample(env_->action_space(), rng, std::span(actions_).subspan(t * action_size_, action_size_));
  }
  // Record where the episodes end on these actions; the last step of the cycle always ends one.
  reset_after_.assign(cycle_steps_, 0);
  env_->reset(seed_);
  for (std::size_t t = 0; t < cycle_steps_; ++t) {
    const Step step = env_->step(std::span(actions_).subspan(t * action_size_, action_size_));
    if (!step.terminated && !step.truncated && t + 1 < cycle_steps_) continue;
    reset_after_[t] = 1;
    const bool cycle_ends = t + 1 == cycle_steps_;
    reset_seeds_.push_back(cycle_ends ? seed_ : seed_ + reset_seeds_.size() + 1);
    env_->reset(reset_seeds_.back());
  }
  has_physics_ = env_->step_physics_only(std::span(actions_).first(action_size_));
  env_->reset(seed_);
}

void EnvWorkload::run(std::size_t steps, bool physics_only) {
  Env& env = *env_;
  for (std::size_t n = 0; n < steps; ++n) {
    const std::span<const double> action(actions_.data() + step_ * action_size_, action_size_);
    if (physics_only) {
      keep(env.step_physics_only(action));
    } else {
      keep(env.step(action));
    }
    if (reset_after_[step_]) {
      keep(env.reset(reset_seeds_[next_reset_]));
      next_reset_ = next_reset_ + 1 == reset_seeds_.size() ? 0 : next_reset_ + 1;
    }
    step_ = step_ + 1 == cycle_steps_ ? 0 : step_ + 1;
  }
}

void EnvWorkload::run_env(std::size_t steps) { run(steps, false); }
void EnvWorkload::run_physics(std::size_t steps) { run(steps, true); }

void EnvWorkload::run_resets(std::size_t count) {
  for (std::size_t n = 0; n < count; ++n) {
    keep(env_->reset(reset_seeds_[next_reset_]));
    next_reset_ = next_reset_ + 1 == reset_seeds_.size() ? 0 : next_reset_ + 1;
  }
}

VectorWorkload::VectorWorkload(const std::string& id, int num_envs, const VectorEnvOptions& options)
    : envs_(id, num_envs, options),
      asynchronous_(envs_.batch_size() < num_envs),
      actions_(sampled_batches(envs_.action_space(), num_envs, options.seed)),
      sent_actions_(envs_.batch_size() * envs_.act_dim()) {
  envs_.reset();
  if (!asynchronous_) return;
  std::vector<int> all_ids(num_envs);
  for (int i = 0; i < num_envs; ++i) all_ids[i] = i;
  envs_.send(actions_[0], all_ids);
}

void VectorWorkload::run(std::size_t batches) {
  const std::size_t act_dim = envs_.act_dim();
  for (std::size_t n = 0; n < batches; ++n) {
    const std::vector<double>& actions = actions_[batch_];
    batch_ = batch_ + 1 == actions_.size() ? 0 : batch_ + 1;
    if (!asynchronous_) {
      keep(envs_.step(actions));
      continue;
    }
    const VectorStep received = envs_.recv();
    for (std::size_t r = 0; r < received.env_ids.size(); ++r) {
      std::copy_n(actions.begin() + received.env_ids[r] * act_dim, act_dim, sent_actions_.begin() + r * act_dim);
    }
    envs_.send(sent_actions_, received.env_ids);
  }
}

PlainLoopWorkload::PlainLoopWorkload(const std::string& id, int num_envs, std::uint64_t seed)
    : reward_(num_envs), cost_(num_envs), terminated_(num_envs), truncated_(num_envs) {
  for (int i = 0; i < num_envs; ++i) {
    envs_.push_back(make(id));
    envs_.back()->reset(seed + i);
  }
  act_dim_ = flat_size(envs_.front()->action_space());
  actions_ = sampled_batches(envs_.front()->action_space(), num_envs, seed);
}

void PlainLoopWorkload::run(std::size_t batches) {
  for (std::size_t n = 0; n < batches; ++n) {
    const std::vector<double>& actions = actions_[batch_];
    batch_ = batch_ + 1 == actions_.size() ? 0 : batch_ + 1;
    for (std::size_t i = 0; i < envs_.size(); ++i) {
      Env& env = *envs_[i];
      if (env.needs_reset()) {
        keep(env.reset());
        reward_[i] = cost_[i] = 0.0;
        terminated_[i] = truncated_[i] = 0;
        continue;
      }
      const Step step = env.step(std::span(actions).subspan(i * act_dim_, act_dim_));
      reward_[i] = step.reward;
      cost_[i] = step.cost;
      terminated_[i] = step.terminated;
      truncated_[i] = step.truncated;
    }
    keep(reward_);
  }
}

double heap_bytes_per_env(const std::string& id, int count) {
  make(id)->reset(0);  // first-use allocations of the registry and the env's family are not per instance
  std::vector<std::unique_ptr<Env>> envs;
  envs.reserve(count);
  const std::size_t before = heap_in_use();
  for (int i = 0; i < count; ++i) {
    envs.push_back(make(id));
    envs.back()->reset(i);
  }
  const std::size_t after = heap_in_use();
  return after > before ? static_cast<double>(after - before) / count : 0.0;
}

double measure_rate(const std::function<void(std::size_t)>& run, double units_per_call, double seconds) {
  using Clock = std::chrono::steady_clock;
  run(1);
  for (std::size_t calls = 1;; calls *= 2) {
    const auto start = Clock::now();
    run(calls);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (elapsed >= seconds) return static_cast<double>(calls) * units_per_call / elapsed;
  }
}

double median_rate(const std::function<void(std::size_t)>& run, double units_per_call, double seconds,
                   int repetitions) {
  std::vector<double> rates;
  for (int r = 0; r < repetitions; ++r) rates.push_back(measure_rate(run, units_per_call, seconds));
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

}  // namespace safegym::bench
