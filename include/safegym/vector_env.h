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

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <safegym/env.h>
#include <safegym/env_spec.h>
#include <safegym/params.h>
#include <safegym/space.h>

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
  // A Dict observation's UInt8 parts (images), row r's obs_bytes_dim bytes in entry order (observation_parts()
  // gives each part's offset in a row); empty for other spaces. final_obs_bytes as final_obs.
  std::span<const std::uint8_t> obs_bytes;        // rows x obs_bytes_dim
  std::span<const std::uint8_t> final_obs_bytes;  // rows x obs_bytes_dim, SameStep only
};

class VectorEnvImpl;

class VectorEnv {
 public:
  // Builds num_envs envs of `id` (parameters in the id string and/or options.params, as make() takes them).
  // Throws std::invalid_argument for num_envs < 1, num_threads < 0 or a batch_size outside 0..num_envs.
  VectorEnv(const std::string& id, int num_envs, VectorEnvOptions options = {});
  ~VectorEnv();
  VectorEnv(VectorEnv&&) noexcept;
  VectorEnv& operator=(VectorEnv&&) noexcept;
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  // Reset every env: the first call seeds env i with seed + i, later calls continue each env's stream.
  // Throws std::logic_error while sent envs have not been received.
  VectorStep reset();
  // Reset every env, env i with seeds[i] (Gymnasium's reset(seed=...)), on the calling thread; later reset()s
  // continue from these seeds. Throws std::invalid_argument unless seeds.size() == num_envs (nothing changes), and
  // std::logic_error while sent envs have not been received.
  VectorStep reset(std::span<const std::uint64_t> seeds);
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

  int num_envs() const;
  int num_threads() const;
  int batch_size() const;
  AutoresetMode autoreset_mode() const;
  const EnvSpec& spec() const;
  const Space& observation_space() const;
  const Space& action_space() const;
  std::span<const ObsSlice> observation_layout() const;
  const std::vector<std::string>& info_names() const;
  std::size_t obs_dim() const;
  // Bytes of a row's UInt8 observation parts (byte_size(observation_space())).
  std::size_t obs_bytes_dim() const;
  // The observation's typed parts; offsets are within a row of obs (Float64) or obs_bytes (UInt8).
  const ObsParts& observation_parts() const;
  std::size_t act_dim() const;
  std::size_t info_dim() const;

 private:
  std::unique_ptr<VectorEnvImpl> impl_;
};

}  // namespace safegym
