// WorkerPool: a fixed set of threads, created once, that each run a job when asked (VectorEnv's executor).
// Every worker has its own wake-up word, so a job can go to some workers only, and waking costs one store and
// a notify per worker. Workers spin for a while after a job before they sleep, so a next job that follows
// quickly (the next step of a small env) starts without a system call.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace safegym {

class WorkerPool {
 public:
  // task.run(task.context, worker) runs on worker `worker`. Starts that reach a worker before it picked up the
  // previous one are served by one run, so a task may be started again without wait() in between only if it
  // is idempotent (drain a queue), and a different task only after wait().
  struct Task {
    void (*run)(void* context, int worker);
    void* context;
  };

  // `pin_threads` pins worker w to CPU (w + 1) mod the CPU count, leaving CPU 0 to the calling thread.
  WorkerPool(int num_workers, bool pin_threads, std::chrono::microseconds spin);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()); }
  // Run `task` on workers 0 .. count-1 and return at once; `task` must stay alive until wait() returns.
  void start(int count, const Task& task);
  // Block until every job started so far has returned.
  void wait();

 private:
  struct alignas(64) Worker {
    std::atomic<std::uint32_t> wake{0};  // incremented once per start() that includes this worker
    std::atomic<const Task*> task{nullptr};
    std::thread thread;
  };

  void run(Worker& worker, int index);

  std::chrono::microseconds spin_;
  alignas(64) std::atomic<std::uint32_t> running_{0};  // starts not yet finished, over all workers
  std::atomic<bool> stopping_{false};
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace safegym
