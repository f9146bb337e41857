// The off-policy agents' memory: a ring of the last `capacity` transitions, allocated once at construction so a
// long run never reallocates, and sampled uniformly into a caller-owned batch (also allocated once).
#pragma once

#include <safegym/safegym.h>

#include "baselines/nn/eigen_types.h"
#include "harness/state_archive.h"

namespace safegym::baselines::offpolicy {

using nn::Matrix;
using nn::Real;
using nn::RowVector;
using nn::Vector;

// A sampled minibatch, one transition per column.
struct ReplayBatch {
  Matrix<Real> observations;
  Matrix<Real> actions;  // the actor's units: each coordinate in [-1, 1]
  RowVector<Real> rewards;
  RowVector<Real> costs;
  RowVector<Real> terminals;  // 1 if the episode ended in a terminal state (no bootstrap), else 0
  Matrix<Real> next_observations;
};

class ReplayBuffer {
 public:
  ReplayBuffer(long long capacity, int observation_size, int action_size);

  void store(const Eigen::Ref<const Vector<Real>>& observation, const Eigen::Ref<const Vector<Real>>& action,
             Real reward, Real cost,
             const Vector<Real>& next_observation, bool terminal);
  // `batch_size` transitions drawn uniformly with replacement; the buffer must not be empty.
  void sample(int batch_size, Rng& rng, ReplayBatch& batch) const;

  long long size() const { return size_; }
  long long capacity() const { return capacity_; }
  int observation_size() const { return static_cast<int>(observations_.rows()); }
  int action_size() const { return static_cast<int>(actions_.rows()); }

  // Only the filled part is stored; loading refuses a buffer of another shape.
  void serialize(harness::StateArchive& archive);

 private:
  long long capacity_;
  long long next_ = 0;  // where the next transition goes
  long long size_ = 0;
  Matrix<Real> observations_;
  Matrix<Real> actions_;
  RowVector<Real> rewards_;
  RowVector<Real> costs_;
  RowVector<Real> terminals_;
  Matrix<Real> next_observations_;
};

}  // namespace safegym::baselines::offpolicy
