#include "baselines/nn/parallel_tasks.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "common/worker_pool.h"

namespace safegym::baselines::nn {
namespace {

// Idle workers poll this long before they sleep: the next task list of an update (the next minibatch's or
// pass's) usually follows within it.
constexpr std::chrono::microseconds kSpin{200};

}  // namespace

ParallelTasks::ParallelTasks(int threads) : threads_(threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  if (threads > 1) pool_ = std::make_unique<WorkerPool>(threads - 1, /*pin_threads=*/false, kSpin);
}

ParallelTasks::~ParallelTasks() = default;

void ParallelTasks::run_tasks(std::span<const Task> tasks) {
  if (tasks.size() > errors_.size()) throw std::logic_error("ParallelTasks: more than 8 tasks at once");
  if (threads_ == 1 || tasks.size() == 1) {
    for (const Task& task : tasks) task.run(task.callable);
    return;
  }
  tasks_ = tasks;
  for (std::size_t i = 0; i < tasks.size(); ++i) errors_[i] = nullptr;
  next_.store(0, std::memory_order_relaxed);
  const int helpers = static_cast<int>(std::min<std::size_t>(tasks.size(), static_cast<std::size_t>(threads_))) - 1;
  pool_->start(helpers, worker_task_);
  claim_and_run();
  pool_->wait();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (errors_[i]) std::rethrow_exception(errors_[i]);
  }
}

void ParallelTasks::work(void* self, int) { static_cast<ParallelTasks*>(self)->claim_and_run(); }

void ParallelTasks::claim_and_run() {
  for (;;) {
    const std::size_t index = next_.fetch_add(1, std::memory_order_acq_rel);
    if (index >= tasks_.size()) return;
    try {
      tasks_[index].run(tasks_[index].callable);
    } catch (...) {
      errors_[index] = std::current_exception();
    }
  }
}

}  // namespace safegym::baselines::nn
