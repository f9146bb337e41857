// VectorEnv: num_envs copies of one env stepped as a batch by a fixed pool of worker threads, EnvPool's
// design (spec/api_and_performance.md §1): the envs write straight into preallocated batch buffers, each
// into its own rows; a step splits the envs into one contiguous chunk per thread, so the results are the
// same whatever the thread count. Autoreset follows Gymnasium's modes (docs/vector_env.md).
//
//   safegym::VectorEnv envs("SafetyCartPole-v0", 4096, {.num_threads = 2, .seed = 7});
//   safegym::VectorStep batch = envs.reset();            // batch.obs: 4096 x 4, row-major
//   batch = envs.step(actions);                          // actions: 4096 x 1, row-major
//
// Asynchronous use (batch_size < num_envs): send() hands actions for some envs to the workers and returns
// at once; recv() returns the first batch_size envs to finish, with their ids:
//   envs.reset();  envs.send(actions_for_all, all_ids);
//   for (;;) { batch = envs.recv(); envs.send(policy(batch), batch.env_ids); }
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

#include "environments/core/env.h"
#include "environments/core/env_spec.h"
#include "environments/core/params.h"
#include "environments/core/space.h"
#include "environments/core/worker_pool.h"

namespace safegym {

// What the step after an episode's end does (Gymnasium's AutoresetMode).
enum class AutoresetMode {
  // The ending step returns the terminal observation; the env's next step resets it instead (continuing its
  // generator stream), ignores its action and returns reward 0, cost 0, no flags and the reset observation.
  NextStep,
  // The ending step resets the env at once: obs and info hold the reset observation and info, final_obs and
  // final_info the terminal ones, has_final is 1; reward, cost and the flags are the ending step's.
  SameStep,
};

// "next_step" or "same_step".
const char* to_string(AutoresetMode mode);

struct VectorEnvOptions {
  int num_threads = 0;          // 0 = min(num_envs, hardware threads); the calling thread is one of them in step()
  std::uint64_t seed = 0;       // env i is seeded seed + i by the first reset()
  AutoresetMode autoreset_mode = AutoresetMode::NextStep;
  int batch_size = 0;           // envs per recv(); 0 = num_envs
  Params params{};              // env parameters, as for make(id, params)
  bool pin_threads = false;     // pin worker w to CPU w + 1 (pthread_setaffinity_np)
  // How long an idle thread polls for work before it sleeps; 0 sleeps at once (best on an oversubscribed
  // machine, at the price of a wake-up per step).
  std::chrono::microseconds spin{std::chrono::microseconds(100)};
};

// Views of one batch, row r belonging to env env_ids[r]. They stay valid until the next reset(), step(),
// send() or recv() of the VectorEnv.
struct VectorStep {
  std::span<const double> obs;              // rows x obs_dim
  std::span<const double> reward;           // rows
  std::span<const double> cost;             // rows
  std::span<const std::uint8_t> terminated; // rows, 0 or 1
  std::span<const std::uint8_t> truncated;  // rows, 0 or 1
  std::span<const double> info;             // rows x info_dim, in the order of info_names()
  std::span<const int> env_ids;             // rows; 0 .. num_envs-1 in order for reset() and step()
  // SameStep only (empty otherwise): whether the row's episode ended, and its terminal observation and info.
  std::span<const std::uint8_t> has_final;  // rows
  std::span<const double> final_obs;        // rows x obs_dim, meaningful where has_final is 1
  std::span<const double> final_info;       // rows x info_dim, meaningful where has_final is 1
};

class VectorEnv {
 public:
  // Builds num_envs envs of `id` (parameters in the id string and/or options.params, as make() takes them).
  // Throws std::invalid_argument for num_envs < 1, num_threads < 0 or a batch_size outside 0..num_envs.
  VectorEnv(const std::string& id, int num_envs, VectorEnvOptions options = {});
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  // Reset every env: the first call seeds env i with seed + i, later calls continue each env's stream.
  // Throws std::logic_error while sent envs have not been received.
  VectorStep reset();
  // Reset env `env_id` alone with `seed`, rewriting only its row (a harness that gives every episode its own seed,
  // so that it can replay one later). Runs on the calling thread. The batch counts as started once every env has
  // been reset, by reset() or by this. Throws std::invalid_argument for an id out of range, std::logic_error while
  // sent envs are not received. Returns the env's observation (its row of the batch).
  std::span<const double> reset_one(int env_id, std::uint64_t seed);
  // Env `env_id` itself, bound to its rows of the batch buffers: for replaying an episode into it on the calling
  // thread. Not while a step(), send() or recv() is under way.
  Env& env(int env_id);
  // Step every env with actions (num_envs x act_dim, row-major). The whole batch is checked before any env
  // moves: a wrong size, NaN/inf, or a bad discrete index throws std::invalid_argument naming the env index,
  // and nothing changes. std::logic_error before the first reset() or while sent envs are not received.
  VectorStep step(std::span<const double> actions);

  // Asynchronous stepping: queue one step of each env in env_ids (actions: env_ids.size() x act_dim) and
  // return at once. Checked first like step(); also throws std::invalid_argument for an id out of range or
  // given twice, and std::logic_error for an env already sent and not yet received, or before reset().
  void send(std::span<const double> actions, std::span<const int> env_ids);
  // The first batch_size sent envs to finish, in the order they finished. Blocks until they have; throws
  // std::logic_error if fewer than batch_size envs are sent and not yet received (it would wait forever).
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
  std::size_t act_dim() const { return act_dim_; }
  std::size_t info_dim() const { return info_dim_; }

 private:
  // The per-env outputs of one batch: a row per env (reset/step) or per received env (a recv batch).
  struct Batch {
    Batch(std::size_t rows, std::size_t obs_dim, std::size_t info_dim, bool with_final);
    VectorStep view() const;

    std::vector<double> obs, reward, cost, info, final_obs, final_info;
    std::vector<std::uint8_t> terminated, truncated, has_final;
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
  std::size_t obs_dim_, act_dim_, info_dim_;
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
