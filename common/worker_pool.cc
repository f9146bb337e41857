#include "common/worker_pool.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>

#include "common/spin_wait.h"

namespace safegym {
namespace {

void pin_to_cpu(std::thread& thread, int cpu) {
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  CPU_SET(cpu, &cpus);
  // Pinning is a speed hint: a CPU the process may not use leaves the thread unpinned.
  (void)pthread_setaffinity_np(thread.native_handle(), sizeof(cpus), &cpus);
}

}  // namespace

WorkerPool::WorkerPool(int num_workers, bool pin_threads, std::chrono::microseconds spin) : spin_(spin) {
  const int cpu_count = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int index = 0; index < num_workers; ++index) {
    // The thread is given its Worker, never an index into workers_: the vector grows while the first threads run
    // (ThreadSanitizer found a worker reading workers_ while push_back reallocated it).
    Worker& worker = *workers_.emplace_back(std::make_unique<Worker>());
    worker.thread = std::thread([this, &worker, index] { run(worker, index); });
    if (pin_threads) pin_to_cpu(worker.thread, (index + 1) % cpu_count);
  }
}

WorkerPool::~WorkerPool() {
  wait();
  stopping_.store(true, std::memory_order_release);
  for (auto& worker : workers_) {
    worker->wake.fetch_add(1, std::memory_order_release);
    worker->wake.notify_one();
  }
  for (auto& worker : workers_) worker->thread.join();
}

void WorkerPool::start(int count, const Task& task) {
  running_.fetch_add(static_cast<std::uint32_t>(count), std::memory_order_relaxed);
  for (int index = 0; index < count; ++index) {
    workers_[index]->task.store(&task, std::memory_order_relaxed);
    workers_[index]->wake.fetch_add(1, std::memory_order_release);
    workers_[index]->wake.notify_one();
  }
}

void WorkerPool::wait() {
  spin_then_wait(running_, [](std::uint32_t running) { return running == 0; }, spin_);
}

void WorkerPool::run(Worker& worker, int index) {
  std::uint32_t seen = 0;
  for (;;) {
    const auto woken = [seen](std::uint32_t value) { return value != seen; };
    const std::uint32_t wake = spin_then_wait(worker.wake, woken, spin_);
    if (stopping_.load(std::memory_order_acquire)) return;
    const Task& task = *worker.task.load(std::memory_order_relaxed);
    task.run(task.context, index);
    // Starts that arrived before the job ran were served by this one run.
    const std::uint32_t served = wake - seen;
    seen = wake;
    if (running_.fetch_sub(served, std::memory_order_acq_rel) == served) running_.notify_all();
  }
}

}  // namespace safegym
