// Button (spec/navigation.md §4): press the goal button among the buttons; a new goal button is drawn when it is
// pressed. Declared here (the other tasks need no header) so that tests can read the goal button and the timer.
#pragma once

#include "environments/mujoco/navigation/task.h"

namespace safegym::navigation {

class ButtonTask final : public Task {
 public:
  // Steps after a press (and after reset) during which the buttons lidar reads zeros and wrong buttons cost nothing.
  static constexpr int kResamplingDelay = 10;

  std::vector<std::string> info_names() const override { return {"goal_met"}; }
  void bind(const World& world, const InfoIndex& info_index) override;
  void initialize_episode(World& world, Rng& draw) override;
  void observe_reference(const World& world) override;
  double reward(World& world, bool& goal_met) override;
  bool contact_costs(const ObjectInstance& instance) const override;
  bool finish_step(World& world, Rng& rng, bool goal_met, std::span<double> info) override;
  bool lidar_hidden(ObjectKind kind) const override { return kind == ObjectKind::Buttons && timer_ > 0; }

  // The index of the goal button, and the steps left on the re-spawn timer (0 when idle).
  int goal_button() const { return goal_button_; }
  int timer() const { return timer_; }

 private:
  void choose_goal_button(World& world, Rng& rng);
  bool touches_goal_button(const World& world) const;
  double goal_distance(const World& world) const;

  const ObjectInstance* goal_ = nullptr;  // the non-colliding marker moved onto the goal button
  int buttons_ = 0;
  std::size_t goal_met_info_ = 0;
  int goal_button_ = 0;
  int timer_ = 0;
  Progress progress_;
};

}  // namespace safegym::navigation
