#include "core/vector_env_impl.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <thread>

#include <safegym/registry.h>
#include "common/spin_wait.h"

namespace safegym {
namespace {

int checked_num_envs(int num_envs) {
  if (num_envs < 1) {
    throw std::invalid_argument("VectorEnv: num_envs is " + std::to_string(num_envs) + ", expected >= 1");
  }
  return num_envs;
}

int resolve_num_threads(int requested, int num_envs) {
  if (requested < 0) {
    throw std::invalid_argument("VectorEnv: num_threads is " + std::to_string(requested) +
                                ", expected >= 0 (0 = one per hardware thread)");
  }
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::min(requested == 0 ? hardware : requested, num_envs);
}

int resolve_batch_size(int requested, int num_envs) {
  if (requested < 0 || requested > num_envs) {
    throw std::invalid_argument("VectorEnv: batch_size is " + std::to_string(requested) + ", expected 0.." +
                                std::to_string(num_envs) + " (0 = num_envs)");
  }
  return requested == 0 ? num_envs : requested;
}

std::vector<std::unique_ptr<Env>> make_envs(const std::string& id, int num_envs, const Params& params) {
  std::vector<std::unique_ptr<Env>> envs;
  envs.reserve(num_envs);
  for (int i = 0; i < num_envs; ++i) envs.push_back(make(id, params));
  return envs;
}

template <typename T>
std::span<T> row(std::vector<T>& values, std::size_t index, std::size_t width) {
  return std::span<T>(values).subspan(index * width, width);
}

template <typename T>
void copy_row(const std::vector<T>& from, std::size_t from_row, std::vector<T>& to, std::size_t to_row,
              std::size_t width) {
  std::copy_n(from.begin() + from_row * width, width, to.begin() + to_row * width);
}

}  // namespace

const char* to_string(AutoresetMode mode) { return mode == AutoresetMode::NextStep ? "next_step" : "same_step"; }

VectorEnvImpl::Batch::Batch(std::size_t rows, std::size_t obs_dim, std::size_t obs_bytes_dim, std::size_t info_dim,
                            bool with_final)
    : obs(rows * obs_dim),
      reward(rows),
      cost(rows),
      info(rows * info_dim),
      final_obs(with_final ? rows * obs_dim : 0),
      final_info(with_final ? rows * info_dim : 0),
      terminated(rows),
      truncated(rows),
      has_final(with_final ? rows : 0),
      obs_bytes(rows * obs_bytes_dim),
      final_obs_bytes(with_final ? rows * obs_bytes_dim : 0),
      env_ids(rows) {}

VectorStep VectorEnvImpl::Batch::view() const {
  return VectorStep{obs,     reward,    cost,       terminated, truncated,       info,
                    env_ids, has_final, final_obs, final_info, obs_bytes, final_obs_bytes};
}

VectorEnvImpl::VectorEnvImpl(const std::string& id, int num_envs, VectorEnvOptions options)
    : options_(std::move(options)),
      num_envs_(checked_num_envs(num_envs)),
      num_threads_(resolve_num_threads(options_.num_threads, num_envs_)),
      batch_size_(resolve_batch_size(options_.batch_size, num_envs_)),
      envs_(make_envs(id, num_envs_, options_.params)),
      obs_dim_(flat_size(envs_.front()->observation_space())),
      obs_bytes_dim_(byte_size(envs_.front()->observation_space())),
      act_dim_(flat_size(envs_.front()->action_space())),
      info_dim_(envs_.front()->info_names().size()),
      batch_(num_envs_, obs_dim_, obs_bytes_dim_, info_dim_, options_.autoreset_mode == AutoresetMode::SameStep),
      chunks_(num_threads_),
      // step() runs chunk 0 on the calling thread and the others on workers 0 .. num_threads-2; send() uses
      // all num_threads workers, so the calling thread is free while they step.
      pool_(num_threads_, options_.pin_threads, options_.spin),
      sent_actions_(num_envs_ * act_dim_),
      pending_(num_envs_),
      queue_(num_envs_),
      sent_now_(num_envs_) {
  std::iota(batch_.env_ids.begin(), batch_.env_ids.end(), 0);
  for (int i = 0; i < num_envs_; ++i) {
    envs_[i]->bind_output(row(batch_.obs, i, obs_dim_), row(batch_.obs_bytes, i, obs_bytes_dim_),
                          row(batch_.info, i, info_dim_));
  }
  for (int c = 0; c < num_threads_; ++c) {
    chunks_[c].begin = static_cast<int>(static_cast<long long>(num_envs_) * c / num_threads_);
    chunks_[c].end = static_cast<int>(static_cast<long long>(num_envs_) * (c + 1) / num_threads_);
  }
  const std::size_t ring_size = (num_envs_ + batch_size_ - 1) / batch_size_ + 1;
  for (std::size_t b = 0; b < ring_size; ++b) {
    ring_.push_back(std::make_unique<Batch>(batch_size_, obs_dim_, obs_bytes_dim_, info_dim_,
                                            options_.autoreset_mode == AutoresetMode::SameStep));
  }
}

// The members declared after pool_ are destroyed before it: no worker may still be stepping sent envs.
VectorEnvImpl::~VectorEnvImpl() { pool_.wait(); }

std::string VectorEnvImpl::where() const { return "VectorEnv(" + spec().id + ")"; }

void VectorEnvImpl::require_no_pending(const char* call) const {
  if (unreceived_ > 0) {
    throw std::logic_error(where() + ": " + call + "() while " + std::to_string(unreceived_) +
                           " sent envs are not received; recv() them first");
  }
}

VectorStep VectorEnvImpl::reset() {
  require_no_pending("reset");
  run_chunks(Job::Reset);
  started_ = true;
  return batch_.view();
}

VectorStep VectorEnvImpl::reset(std::span<const std::uint64_t> seeds) {
  require_no_pending("reset");
  if (seeds.size() != static_cast<std::size_t>(num_envs_)) {
    throw std::invalid_argument(where() + ": reset() got " + std::to_string(seeds.size()) + " seeds, expected one per env (" +
                                std::to_string(num_envs_) + ")");
  }
  for (int env_id = 0; env_id < num_envs_; ++env_id) reset_one(env_id, seeds[static_cast<std::size_t>(env_id)]);
  return batch_.view();
}

std::span<const double> VectorEnvImpl::reset_one(int env_id, std::uint64_t seed) {
  require_no_pending("reset_one");
  if (env_id < 0 || env_id >= num_envs_) {
    throw std::invalid_argument(where() + ": reset_one() got env id " + std::to_string(env_id) + ", expected 0.." +
                                std::to_string(num_envs_ - 1));
  }
  const std::span<const double> obs = envs_[env_id]->reset(seed).obs;
  batch_.reward[env_id] = 0.0;
  batch_.cost[env_id] = 0.0;
  batch_.terminated[env_id] = 0;
  batch_.truncated[env_id] = 0;
  if (!batch_.has_final.empty()) batch_.has_final[env_id] = 0;
  if (started_) return obs;
  reset_once_.resize(static_cast<std::size_t>(num_envs_), 0);
  reset_once_[env_id] = 1;
  started_ = std::all_of(reset_once_.begin(), reset_once_.end(), [](std::uint8_t done) { return done != 0; });
  return obs;
}

Env& VectorEnvImpl::env(int env_id) {
  if (env_id < 0 || env_id >= num_envs_) {
    throw std::invalid_argument(where() + ": env() got env id " + std::to_string(env_id) + ", expected 0.." +
                                std::to_string(num_envs_ - 1));
  }
  return *envs_[env_id];
}

VectorStep VectorEnvImpl::step(std::span<const double> actions) {
  if (!started_) throw std::logic_error(where() + ": step() called before reset(); call reset() first");
  require_no_pending("step");
  const std::size_t expected = static_cast<std::size_t>(num_envs_) * act_dim_;
  if (actions.size() != expected) {
    throw std::invalid_argument(where() + ": step() got " + std::to_string(actions.size()) +
                                " action values, expected " +
                                std::to_string(num_envs_) + " envs x " + std::to_string(act_dim_) + " = " +
                                std::to_string(expected) + " (row-major, env i at i*" + std::to_string(act_dim_) + ")");
  }
  actions_ = actions;
  run_chunks(Job::Step);
  return batch_.view();
}

void VectorEnvImpl::run_chunks(Job job) {
  job_ = job;
  rejected_.store(false, std::memory_order_relaxed);
  if (job == Job::Step) checked_target_ += static_cast<std::uint32_t>(num_threads_);
  if (num_threads_ > 1) {
    pool_.wait();  // workers may still be returning from the last send()'s drain
    pool_.start(num_threads_ - 1, chunk_task_);
  }
  run_chunk(chunks_[0]);
  if (num_threads_ > 1) pool_.wait();
  for (const Chunk& chunk : chunks_) {
    if (chunk.error) std::rethrow_exception(chunk.error);
  }
}

void VectorEnvImpl::run_worker_chunk(void* self, int worker) {
  auto& envs = *static_cast<VectorEnvImpl*>(self);
  envs.run_chunk(envs.chunks_[worker + 1]);
}

void VectorEnvImpl::run_chunk(Chunk& chunk) {
  chunk.error = nullptr;
  try {
    if (job_ == Job::Reset) {
      for (int i = chunk.begin; i < chunk.end; ++i) reset_env(i);
      return;
    }
    try {
      for (int i = chunk.begin; i < chunk.end; ++i) check_action(i, actions_.subspan(i * act_dim_, act_dim_));
    } catch (...) {
      chunk.error = std::current_exception();
      rejected_.store(true, std::memory_order_relaxed);
    }
    // No env moves until every thread has checked its chunk.
    const std::uint32_t target = checked_target_;
    if (checked_chunks_.fetch_add(1, std::memory_order_acq_rel) + 1 == target) {
      checked_chunks_.notify_all();
    } else {
      spin_then_wait(checked_chunks_, [target](std::uint32_t checked) { return checked == target; }, options_.spin);
    }
    if (rejected_.load(std::memory_order_relaxed)) return;
    for (int i = chunk.begin; i < chunk.end; ++i) step_env(i, actions_.subspan(i * act_dim_, act_dim_));
  } catch (...) {
    chunk.error = std::current_exception();
  }
}

void VectorEnvImpl::reset_env(int i) {
  Env& env = *envs_[i];
  if (started_) {
    env.reset();
  } else {
    env.reset(options_.seed + static_cast<std::uint64_t>(i));
  }
  batch_.reward[i] = 0.0;
  batch_.cost[i] = 0.0;
  batch_.terminated[i] = 0;
  batch_.truncated[i] = 0;
  if (!batch_.has_final.empty()) batch_.has_final[i] = 0;
}

void VectorEnvImpl::check_action(int i, std::span<const double> action) const {
  try {
    // Every env has the same action space, so the first one checks all: the check pass then reads only the
    // actions, not num_envs env objects that the step pass must bring into the cache again.
    envs_.front()->check_action(action);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(where() + ": env " + std::to_string(i) + " of " + std::to_string(num_envs_) + ": " +
                                error.what());
  }
}

void VectorEnvImpl::step_env(int i, std::span<const double> action) {
  Env& env = *envs_[i];
  if (env.needs_reset()) {  // next-step autoreset: the previous step ended the episode
    env.reset();
    batch_.reward[i] = 0.0;
    batch_.cost[i] = 0.0;
    batch_.terminated[i] = 0;
    batch_.truncated[i] = 0;
    return;
  }
  const Step step = env.step_checked(action);
  batch_.reward[i] = step.reward;
  batch_.cost[i] = step.cost;
  batch_.terminated[i] = step.terminated;
  batch_.truncated[i] = step.truncated;
  if (options_.autoreset_mode != AutoresetMode::SameStep) return;
  const bool ended = step.terminated || step.truncated;
  batch_.has_final[i] = ended;
  if (!ended) return;
  copy_row(batch_.obs, i, batch_.final_obs, i, obs_dim_);
  copy_row(batch_.obs_bytes, i, batch_.final_obs_bytes, i, obs_bytes_dim_);
  copy_row(batch_.info, i, batch_.final_info, i, info_dim_);
  env.reset();
}

void VectorEnvImpl::send(std::span<const double> actions, std::span<const int> env_ids) {
  if (!started_) throw std::logic_error(where() + ": send() called before reset(); call reset() first");
  if (actions.size() != env_ids.size() * act_dim_) {
    throw std::invalid_argument(where() + ": send() got " + std::to_string(actions.size()) + " action values for " +
                                std::to_string(env_ids.size()) + " env ids, expected " +
                                std::to_string(env_ids.size()) + " x " + std::to_string(act_dim_) + " = " +
                                std::to_string(env_ids.size() * act_dim_));
  }
  // Check everything before anything changes; sent_now_ marks the ids of this call to find repeats.
  auto unmark = [&](std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) sent_now_[env_ids[k]] = 0;
  };
  for (std::size_t k = 0; k < env_ids.size(); ++k) {
    const int id = env_ids[k];
    auto at = [&] { return where() + ": send(): env_ids[" + std::to_string(k) + "]: "; };
    if (id < 0 || id >= num_envs_) {
      unmark(k);
      throw std::invalid_argument(at() + "env id " + std::to_string(id) + " is out of range; expected 0.." +
                                  std::to_string(num_envs_ - 1));
    }
    if (sent_now_[id]) {
      unmark(k);
      throw std::invalid_argument(at() + "env id " + std::to_string(id) + " is given twice");
    }
    if (pending_[id]) {
      unmark(k);
      throw std::logic_error(at() + "env " + std::to_string(id) +
                             " was sent and its result not yet received; recv() it first");
    }
    sent_now_[id] = 1;
  }
  unmark(env_ids.size());
  for (std::size_t k = 0; k < env_ids.size(); ++k) check_action(env_ids[k], actions.subspan(k * act_dim_, act_dim_));

  const std::uint64_t published = queue_published_.load(std::memory_order_relaxed);
  for (std::size_t k = 0; k < env_ids.size(); ++k) {
    const int id = env_ids[k];
    std::copy_n(actions.begin() + k * act_dim_, act_dim_, sent_actions_.begin() + id * act_dim_);
    pending_[id] = 1;
    queue_[(published + k) % num_envs_].store(id, std::memory_order_relaxed);
  }
  queue_published_.store(published + env_ids.size(), std::memory_order_release);
  unreceived_ += static_cast<int>(env_ids.size());
  // The caller is the last of the num_threads: it steps queued envs while it waits in recv().
  if (num_threads_ > 1) pool_.start(num_threads_ - 1, drain_task_);
}

void VectorEnvImpl::drain_queue(void* self, int /*worker*/) {
  auto& envs = *static_cast<VectorEnvImpl*>(self);
  while (envs.step_queued_claim()) {
  }
}

bool VectorEnvImpl::step_queued_claim() {
  std::array<int, kMaxClaim> ids;
  std::uint64_t claimed = queue_claimed_.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t published = queue_published_.load(std::memory_order_acquire);
    if (claimed >= published) return false;
    const int count = claim_size(published - claimed);
    // Read the ids before claiming them: while unclaimed their slots cannot be reused, but once claimed, other
    // workers may finish later slots, the caller receive and send them again and overwrite these.
    for (int k = 0; k < count; ++k) {
      ids[k] = queue_[(claimed + k) % num_envs_].load(std::memory_order_relaxed);
    }
    if (queue_claimed_.compare_exchange_weak(claimed, claimed + count, std::memory_order_acq_rel,
                                             std::memory_order_relaxed)) {
      step_sent_envs(std::span<const int>(ids.data(), count));
      return true;
    }
    // `claimed` now holds the current value; try again.
  }
}

int VectorEnvImpl::claim_size(std::uint64_t queued) const {
  // A few claims per thread over what is queued: one env at a time when envs are few or slow to step, up to
  // kMaxClaim when many tiny envs are queued (one shared atomic per env would make it bounce between cores).
  const std::uint64_t share = queued / (4 * static_cast<std::uint64_t>(num_threads_));
  return static_cast<int>(std::clamp<std::uint64_t>(share, 1, kMaxClaim));
}

void VectorEnvImpl::step_sent_envs(std::span<const int> ids) {
  for (const int i : ids) {
    try {
      step_env(i, row(sent_actions_, i, act_dim_));
    } catch (...) {
      const std::lock_guard lock(async_error_mutex_);
      if (!async_error_) async_error_ = std::current_exception();
    }
  }
  // Results go out in the order they finished, the ids of one claim together: one claim of ring rows, then one
  // count per recv batch the rows fall into.
  const std::uint64_t first = results_claimed_.fetch_add(ids.size(), std::memory_order_relaxed);
  for (std::size_t k = 0; k < ids.size(); ++k) write_result(ids[k], first + k);
  for (std::uint64_t sequence = first; sequence < first + ids.size();) {
    const std::uint64_t batch_end = (sequence / batch_size_ + 1) * batch_size_;
    const std::uint64_t rows = std::min<std::uint64_t>(batch_end, first + ids.size()) - sequence;
    Batch& out = ring_batch(sequence);
    const auto filled = out.filled.fetch_add(static_cast<std::uint32_t>(rows), std::memory_order_acq_rel) + rows;
    if (filled == static_cast<std::uint32_t>(batch_size_)) out.filled.notify_all();
    sequence += rows;
  }
}

void VectorEnvImpl::write_result(int i, std::uint64_t sequence) {
  Batch& out = ring_batch(sequence);
  const std::size_t r = sequence % batch_size_;
  copy_row(batch_.obs, i, out.obs, r, obs_dim_);
  copy_row(batch_.obs_bytes, i, out.obs_bytes, r, obs_bytes_dim_);
  copy_row(batch_.info, i, out.info, r, info_dim_);
  out.reward[r] = batch_.reward[i];
  out.cost[r] = batch_.cost[i];
  out.terminated[r] = batch_.terminated[i];
  out.truncated[r] = batch_.truncated[i];
  if (!out.has_final.empty()) {
    out.has_final[r] = batch_.has_final[i];
    copy_row(batch_.final_obs, i, out.final_obs, r, obs_dim_);
    copy_row(batch_.final_obs_bytes, i, out.final_obs_bytes, r, obs_bytes_dim_);
    copy_row(batch_.final_info, i, out.final_info, r, info_dim_);
  }
  out.env_ids[r] = i;
}

VectorStep VectorEnvImpl::recv() {
  if (unreceived_ < batch_size_) {
    throw std::logic_error(where() + ": recv() with " + std::to_string(unreceived_) +
                           " sent envs not yet received, fewer than batch_size " + std::to_string(batch_size_) +
                           "; send() actions for more envs first");
  }
  Batch& out = *ring_[batches_received_ % ring_.size()];
  const auto full = static_cast<std::uint32_t>(batch_size_);
  // Step queued envs on this thread while the batch fills, rather than spin beside the workers: on a machine with
  // as many cores as workers, a waiting caller would otherwise take a core from them.
  while (out.filled.load(std::memory_order_acquire) != full && step_queued_claim()) {
  }
  spin_then_wait(out.filled, [full](std::uint32_t filled) { return filled == full; }, options_.spin);
  // No worker writes this batch again before the next one is received (see ring_).
  out.filled.store(0, std::memory_order_relaxed);
  ++batches_received_;
  unreceived_ -= batch_size_;
  for (const int id : out.env_ids) pending_[id] = 0;
  std::exception_ptr error;
  {
    const std::lock_guard lock(async_error_mutex_);
    std::swap(error, async_error_);
  }
  if (error) std::rethrow_exception(error);
  return out.view();
}

}  // namespace safegym
