// The epoch's steps as they are collected, with GAE (Schulman et al. 2016) computed per finished path for the
// reward and for the cost. Preallocated for the epoch, so collecting allocates nothing.
#pragma once

#include <span>

#include "baselines/nn/eigen_types.h"
#include "baselines/onpolicy/rollout_batch.h"
#include "leaderboard/state_stream.h"

namespace safegym::baselines::onpolicy {

struct Discounting {
  double gamma = 0.99;
  double lambda = 0.95;
};

class RolloutBuffer {
 public:
  RolloutBuffer(int capacity, int observation_size, int action_size, Discounting reward, Discounting cost);

  void store(const nn::Vector<Real>& observation, std::span<const Real> action, Real log_prob, Real reward,
             Real cost, Real reward_value, Real cost_value);
  // Ends the current path: the values after its last step are 0 at a terminal state and the critics' estimates
  // of the next state when the path was cut (time limit, end of epoch).
  void finish_path(Real last_reward_value, Real last_cost_value);

  bool full() const { return size_ == capacity(); }
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(batch_.observations.cols()); }
  // Every path must be finished. The batch stays valid until the next store().
  const RolloutBatch& batch() const { return batch_; }
  void clear() { size_ = path_start_ = 0; }

  void save(harness::StateWriter& out) const;
  void load(harness::StateReader& in);

 private:
  void compute_path(const RowVector<Real>& signal, const RowVector<Real>& values, Real last_value,
                    Discounting discounting, RowVector<Real>& advantages, RowVector<Real>& returns) const;

  Discounting reward_discounting_;
  Discounting cost_discounting_;
  RolloutBatch batch_;
  RowVector<Real> rewards_;
  RowVector<Real> costs_;
  RowVector<Real> reward_values_;
  RowVector<Real> cost_values_;
  int size_ = 0;
  int path_start_ = 0;
};

}  // namespace safegym::baselines::onpolicy
