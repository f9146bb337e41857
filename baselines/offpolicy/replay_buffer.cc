#include "baselines/offpolicy/replay_buffer.h"

#include <stdexcept>
#include <string>

namespace safegym::baselines::offpolicy {
namespace {

// The first `columns` columns of a column-major matrix (or entries of a row vector) are one contiguous block.
// The first `columns` columns of `matrix` (one transition per column).
template <typename Dense>
void serialize_columns(harness::StateArchive& archive, Dense& matrix, long long columns, std::string_view what) {
  archive.f32s({matrix.data(), static_cast<std::size_t>(matrix.rows() * columns)}, what);
}

}  // namespace

ReplayBuffer::ReplayBuffer(long long capacity, int observation_size, int action_size)
    : capacity_(capacity),
      observations_(observation_size, capacity),
      actions_(action_size, capacity),
      rewards_(capacity),
      costs_(capacity),
      terminals_(capacity),
      next_observations_(observation_size, capacity) {
  if (capacity <= 0) throw std::invalid_argument("replay buffer: capacity must be positive, got " +
                                                 std::to_string(capacity));
}

void ReplayBuffer::store(const Eigen::Ref<const Vector<Real>>& observation,
                         const Eigen::Ref<const Vector<Real>>& action, Real reward, Real cost,
                         const Vector<Real>& next_observation, bool terminal) {
  observations_.col(next_) = observation;
  actions_.col(next_) = action;
  rewards_[next_] = reward;
  costs_[next_] = cost;
  terminals_[next_] = terminal ? Real(1) : Real(0);
  next_observations_.col(next_) = next_observation;
  next_ = (next_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

void ReplayBuffer::sample(int batch_size, Rng& rng, ReplayBatch& batch) const {
  if (size_ == 0) throw std::logic_error("replay buffer: cannot sample from an empty buffer");
  batch.observations.resize(observations_.rows(), batch_size);
  batch.actions.resize(actions_.rows(), batch_size);
  batch.rewards.resize(batch_size);
  batch.costs.resize(batch_size);
  batch.terminals.resize(batch_size);
  batch.next_observations.resize(next_observations_.rows(), batch_size);
  for (int k = 0; k < batch_size; ++k) {
    const auto i = static_cast<Eigen::Index>(rng.uniform_int(static_cast<std::uint64_t>(size_)));
    batch.observations.col(k) = observations_.col(i);
    batch.actions.col(k) = actions_.col(i);
    batch.rewards[k] = rewards_[i];
    batch.costs[k] = costs_[i];
    batch.terminals[k] = terminals_[i];
    batch.next_observations.col(k) = next_observations_.col(i);
  }
}

void ReplayBuffer::serialize(harness::StateArchive& archive) {
  archive.section("replay_buffer");
  long long capacity = capacity_;
  long long observation_rows = observations_.rows();
  long long action_rows = actions_.rows();
  archive.integer(capacity);
  archive.integer(observation_rows);
  archive.integer(action_rows);
  if (capacity != capacity_ || observation_rows != observations_.rows() || action_rows != actions_.rows()) {
    archive.fail("a replay buffer of capacity " + std::to_string(capacity) + " for " +
                 std::to_string(observation_rows) + "-dim observations and " + std::to_string(action_rows) +
                 "-dim actions, expected " + std::to_string(capacity_) + ", " +
                 std::to_string(observations_.rows()) + " and " + std::to_string(actions_.rows()));
  }
  archive.integer(next_);
  archive.integer(size_);
  if (size_ < 0 || size_ > capacity_ || next_ < 0 || next_ >= capacity_) {
    archive.fail("a corrupt replay buffer position");
  }
  serialize_columns(archive, observations_, size_, "replay observations");
  serialize_columns(archive, actions_, size_, "replay actions");
  serialize_columns(archive, rewards_, size_, "replay rewards");
  serialize_columns(archive, costs_, size_, "replay costs");
  serialize_columns(archive, terminals_, size_, "replay terminals");
  serialize_columns(archive, next_observations_, size_, "replay next observations");
}

}  // namespace safegym::baselines::offpolicy
