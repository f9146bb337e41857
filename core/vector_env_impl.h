// VectorEnvImpl: the state and workers behind safegym::VectorEnv (include/safegym/vector_env.h documents the
// behaviour; this class implements it and the public class forwards to it), kept out of the installed header so
// the worker pool and the batch buffers are no part of the API.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <safegym/vector_env.h>

#include "common/worker_pool.h"

namespace safegym {

class VectorEnvImpl {
 public:
  // The public class's calls, documented in include/safegym/vector_env.h.
  VectorEnvImpl(const std::string& id, int num_envs, VectorEnvOptions options = {});
  ~VectorEnvImpl();
  VectorEnvImpl(const VectorEnvImpl&) = delete;
  VectorEnvImpl& operator=(const VectorEnvImpl&) = delete;

  VectorStep reset();
  VectorStep reset(std::span<const std::uint64_t> seeds);
  std::span<const double> reset_one(int env_id, std::uint64_t seed);
  Env& env(int env_id);
  VectorStep step(std::span<const double> actions);

  void send(std::span<const double> actions, std::span<const int> env_ids);
  VectorStep recv();

  int num_envs() const { return num_envs_; }
  int num_threads() const { return num_threads_; }
  int batch_size() const { return batch_size_; }
  AutoresetMode autoreset_mode() const { return options_.autoreset_mode; }
  const EnvSpec& spec() const { return envs_.front()->spec(); }
  const Space& observation_space() const { return envs_.front()->observation_space(); }
  const Space& action_space() const { return envs_.front()->action_space(); }
  std::span<const ObsSlice> observation_layout() const { return envs_.front()->observation_layout(); }
  const std::vector<std::string>& info_names() const { return envs_.front()->info_names(); }
  std::size_t obs_dim() const { return obs_dim_; }
  std::size_t obs_bytes_dim() const { return obs_bytes_dim_; }
  const ObsParts& observation_parts() const { return envs_.front()->observation_parts(); }
  std::size_t act_dim() const { return act_dim_; }
  std::size_t info_dim() const { return info_dim_; }

 private:
  // The per-env outputs of one batch: a row per env (reset/step) or per received env (a recv batch).
  struct Batch {
    Batch(std::size_t rows, std::size_t obs_dim, std::size_t obs_bytes_dim, std::size_t info_dim, bool with_final);
    VectorStep view() const;

    std::vector<double> obs, reward, cost, info, final_obs, final_info;
    std::vector<std::uint8_t> terminated, truncated, has_final, obs_bytes, final_obs_bytes;
    std::vector<int> env_ids;
    alignas(64) std::atomic<std::uint32_t> filled{0};  // async: rows written so far
  };
  // The thread's share of a batch job, and the first error it met.
  struct Chunk {
    int begin = 0;
    int end = 0;
    std::exception_ptr error;
  };
  // Step: every thread checks the actions of its chunk, all wait for each other, and only if no action was
  // rejected do they step their chunks.
  enum class Job { Reset, Step };

  // Run `job` over every env, chunk c on thread c (the caller is thread 0), and rethrow the first error.
  void run_chunks(Job job);
  static void run_worker_chunk(void* self, int worker);
  void run_chunk(Chunk& chunk);
  // Reset, check or step env i, writing its row of `batch_`.
  void reset_env(int i);
  void check_action(int i, std::span<const double> action) const;
  void step_env(int i, std::span<const double> action);

  // The most queued envs one worker claims at once in asynchronous mode.
  static constexpr int kMaxClaim = 32;
  static void drain_queue(void* self, int worker);
  // Claim queued envs and step them; false if the queue was empty. Workers and a waiting recv() call it.
  bool step_queued_claim();
  // How many of `queued` envs a worker claims at once.
  int claim_size(std::uint64_t queued) const;
  // Step claimed sent envs, then copy their rows into the next free rows of the recv batch ring.
  void step_sent_envs(std::span<const int> ids);
  void write_result(int i, std::uint64_t sequence);
  Batch& ring_batch(std::uint64_t sequence) { return *ring_[(sequence / batch_size_) % ring_.size()]; }
  void require_no_pending(const char* call) const;
  std::string where() const;  // "VectorEnv(id)", the start of every error message

  VectorEnvOptions options_;
  int num_envs_;
  int num_threads_;
  int batch_size_;
  std::vector<std::unique_ptr<Env>> envs_;
  std::size_t obs_dim_, obs_bytes_dim_, act_dim_, info_dim_;
  bool started_ = false;
  std::vector<std::uint8_t> reset_once_;  // reset_one(): which envs have been reset before started_

  Batch batch_;  // the envs' own rows: every env is bound to row i
  std::vector<Chunk> chunks_;
  Job job_ = Job::Reset;             // of the batch job in progress
  std::span<const double> actions_;  // of the step in progress
  alignas(64) std::atomic<std::uint32_t> checked_chunks_{0};  // the step's barrier; grows by num_threads a step
  std::uint32_t checked_target_ = 0;
  std::atomic<bool> rejected_{false};  // an action of the step in progress was rejected
  const WorkerPool::Task chunk_task_{run_worker_chunk, this};
  const WorkerPool::Task drain_task_{drain_queue, this};
  WorkerPool pool_;

  // Asynchronous mode. Only the caller touches pending_, unreceived_ and batches_received_; the queue is
  // single-producer (send) multi-consumer (workers), a ring of num_envs ids since at most num_envs envs are in
  // flight.
  std::vector<double> sent_actions_;        // num_envs x act_dim, row i for env i
  std::vector<std::uint8_t> pending_;       // sent and not yet received
  int unreceived_ = 0;
  std::vector<std::atomic<int>> queue_;
  std::vector<std::uint8_t> sent_now_;      // send()'s scratch marks, to find an id given twice
  alignas(64) std::atomic<std::uint64_t> queue_published_{0};
  alignas(64) std::atomic<std::uint64_t> queue_claimed_{0};
  alignas(64) std::atomic<std::uint64_t> results_claimed_{0};
  std::uint64_t batches_received_ = 0;
  // ceil(num_envs / batch_size) + 1 batches: the results of every env in flight fit, beside the batch last
  // returned by recv(), which is not overwritten while the caller reads it.
  std::vector<std::unique_ptr<Batch>> ring_;
  std::mutex async_error_mutex_;
  std::exception_ptr async_error_;
};


}  // namespace safegym
