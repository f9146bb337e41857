// A few independent pieces of an update (two critics' gradient steps, an actor's pass beside its critics') run at
// once on a fixed pool of threads, the calling thread being one of them. Each task owns what it writes, so which
// thread runs which task changes nothing: a result is the same bit for bit on 1 thread or on many (the tasks run in
// their given order on 1 thread). No task is split, so no sum is ever taken in another order.
//
//   ParallelTasks tasks(2);
//   tasks.run([&] { fit(reward_critic); }, [&] { fit(cost_critic); }, [&] { step(actor); });
#pragma once

#include <array>
#include <atomic>
#include <exception>
#include <memory>
#include <span>
#include <type_traits>

#include "common/worker_pool.h"

namespace safegym::baselines::nn {

class ParallelTasks {
 public:
  // threads >= 1; 1 runs every task on the calling thread, in order.
  explicit ParallelTasks(int threads);
  ~ParallelTasks();
  ParallelTasks(const ParallelTasks&) = delete;
  ParallelTasks& operator=(const ParallelTasks&) = delete;

  int threads() const { return threads_; }

  // Runs every task (callables taking nothing) and returns when all are done; rethrows the first task's error in
  // task order. No allocation.
  template <typename... Tasks>
  void run(Tasks&&... tasks) {
    const std::array<Task, sizeof...(Tasks)> list{Task{&invoke<std::remove_reference_t<Tasks>>, &tasks}...};
    run_tasks(list);
  }

 private:
  struct Task {
    void (*run)(const void* callable);
    const void* callable;
  };
  // F keeps the callable's own constness, so a const lambda is called as one.
  template <typename F>
  static void invoke(const void* callable) {
    (*static_cast<F*>(const_cast<void*>(callable)))();
  }

  void run_tasks(std::span<const Task> tasks);
  static void work(void* self, int worker);
  void claim_and_run();

  int threads_;
  std::unique_ptr<WorkerPool> pool_;
  const WorkerPool::Task worker_task_{work, this};
  std::span<const Task> tasks_;
  std::array<std::exception_ptr, 8> errors_{};
  alignas(64) std::atomic<std::size_t> next_{0};
};

}  // namespace safegym::baselines::nn
