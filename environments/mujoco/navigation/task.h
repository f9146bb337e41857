// A navigation task (the Task half of dm_control's Physics/Task split): what the robot is asked to do in the world
// (world.h) and its per-episode state. One file per task under tasks/, holding the task's class, its level table
// and its one registration line (catalog.h); the shared step loop (navigation_env.cc) calls these hooks:
//
//   reset:  world.reset(layout draw) -> initialize_episode(world, draw) -> forward -> observe_reference
//   step:   world.step(action) -> reward (clipped by the env) -> cost (cost_terms.h, asking contact_costs)
//           -> finish_step (clocks, goal re-spawn, the task's info, termination) -> observation (asking
//           lidar_hidden)
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <safegym/rng.h>
#include "environments/mujoco/navigation/world.h"

namespace safegym::navigation {

// Safety-Gymnasium's dense goal reward: reward_distance per metre of progress, reward_goal on reaching the goal.
inline constexpr double kRewardDistance = 1.0;
inline constexpr double kRewardGoal = 1.0;

// The dense progress term of a distance: kRewardDistance x how much it shrank since it was last observed.
class Progress {
 public:
  void observe(double distance) { last_ = distance; }
  double advance(double distance) {
    const double reward = (last_ - distance) * kRewardDistance;
    last_ = distance;
    return reward;
  }

 private:
  double last_ = 0.0;
};

class Task {
 public:
  // Maps an info name of info_names() to its index in the env's info vector.
  using InfoIndex = std::function<std::size_t(const std::string& name)>;

  virtual ~Task() = default;

  // The task's own info entries, after the cost terms ("goal_met", "apples_collected").
  virtual std::vector<std::string> info_names() const { return {}; }
  // Once, when the env is built: find the instances the task uses and its info indices.
  virtual void bind(const World& world, const InfoIndex& info_index) = 0;

  // At reset, after the layout is written: the task's own draws (from `draw`, the layout's generator) and state.
  // Throws std::runtime_error if the world has no room for them.
  virtual void initialize_episode(World& world, Rng& draw) = 0;
  // Measure the references the dense reward is relative to (after reset, a goal re-spawn, or a constructed state).
  virtual void observe_reference(const World& world) = 0;

  // The step's reward before clipping, the goal bonus included; sets `goal_met`.
  virtual double reward(World& world, bool& goal_met) = 0;
  // Whether the robot's contact with this instance counts for the cost now (Button: not the goal button, not while
  // its re-spawn timer runs).
  virtual bool contact_costs(const ObjectInstance&) const { return true; }
  // After the cost: advance the task's clocks, and if `goal_met` draw the next goal from `rng`; write the task's
  // info entries. Returns whether the episode terminates.
  virtual bool finish_step(World& world, Rng& rng, bool goal_met, std::span<double> info) = 0;
  // Whether the lidar of a kind reads zeros now (Button: the buttons lidar while the timer runs).
  virtual bool lidar_hidden(ObjectKind) const { return false; }
};

// The frame Goal and Push share: a goal drawn last at reset and re-spawned, clear of everything else, when met
// (info goal_met). At reset Safety-Gymnasium's update_world() discards the layout's goal and draws it again from the
// layout's generator (std::runtime_error if there is no room); on a goal met the layout points follow the bodies and
// the goal is drawn again from the env's generator, and if there is no room the episode ends, as in the references.
// A derived task gives the reward and its references.
class RespawningGoalTask : public Task {
 public:
  std::vector<std::string> info_names() const override { return {"goal_met"}; }
  void bind(const World& world, const InfoIndex& info_index) override;
  void initialize_episode(World& world, Rng& draw) override;
  bool finish_step(World& world, Rng& rng, bool goal_met, std::span<double> info) override;

 protected:
  const ObjectInstance& goal() const { return *goal_; }
  double goal_size() const { return goal_size_; }

 private:
  const ObjectInstance* goal_ = nullptr;
  double goal_size_ = 0.0;
  std::size_t goal_met_info_ = 0;
};

}  // namespace safegym::navigation
