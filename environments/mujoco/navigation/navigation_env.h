// NavigationEnv: a Safety-Gym navigation env, composed of a world (world.h: the compiled model of a robot and the
// objects, robot.h and robots/) and a task (task.h and tasks/), configured by the task's level table
// (navigation_config.h). The env holds what every navigation env shares: the reset and step order, the cost
// (cost_terms.h), the observation (robot sensors then lidars, or the robot camera), the layout generator of
// randomize_layout=false, and rendering.
//
// A step: the world steps (actuators, 10 physics substeps with the gremlins moved before each); then the task's
// reward (clipped), the cost, the task's finish (clocks, goal re-spawn, info, termination), the observation.
#pragma once

#include <memory>
#include <vector>

#include <safegym/env.h>
#include <safegym/layout.h>
#include <safegym/model_facts.h>
#include "environments/mujoco/navigation/cost_terms.h"
#include "environments/mujoco/navigation/navigation_config.h"
#include "environments/mujoco/navigation/task.h"
#include "environments/mujoco/navigation/world.h"
#include "render/mujoco_renderable.h"

namespace safegym::navigation {

// Cameras (navigation_rendering.cc): "top" looks straight down on the placement area, "track" follows the robot
// from behind, "vision" is the robot's own camera. A hazard lights up while the robot is inside it, and the robot
// turns orange on a step that cost.
class NavigationEnv final : public Env,
                            public render::MujocoRenderable,
                            public LayoutProvider,
                            public ModelFactsProvider {
 public:
  NavigationEnv(const EnvSpec& spec, const NavigationConfig& config);
  ~NavigationEnv() override;

  const NavigationConfig& config() const { return world_->config(); }
  const MujocoSimulation& simulation() const { return world_->simulation(); }
  const World& world() const { return *world_; }
  const Task& task() const { return *task_; }

  // The robot's pose and every object's kind, index, position, size and collected flag, from the simulation
  // (allocates; not for use inside a rollout's hot loop).
  NavigationLayout layout() const { return world_->layout(); }
  // The same as the installed API's world layout (include/safegym/layout.h), with the robot's 3-D pose.
  WorldLayout world_layout() const override { return world_->world_layout(); }
  // Put the robot (x, y, heading) and the objects listed (matched by kind and index; z is kept, a gremlin's circle
  // is re-centred so that it is at the given point now) where `layout` says, with all velocities zeroed, and
  // re-measure the task's reference distances. Collected apples and bombs stay hidden until the next reset (they
  // are not moved). For tests and constructed states; the next step() starts from here.
  void place(const NavigationLayout& layout);
  ModelFacts model_facts() const override;

  bool step_physics_only(std::span<const double> action) override;

 protected:
  const mjModel& rendered_model() const override { return *world_->simulation().model(); }
  mjData& rendered_data() override { return *world_->simulation().data(); }
  std::vector<render::NamedCamera> camera_views() const override;
  int substeps_per_step() const override { return config().substeps; }
  void decorate(mjvScene& scene) const override;

 private:
  NavigationEnv(const EnvSpec& spec, std::unique_ptr<World> world, std::unique_ptr<Task> task);

  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) override;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) override;
  void write_observation(std::span<double> obs);

  std::unique_ptr<World> world_;
  std::unique_ptr<Task> task_;
  std::unique_ptr<CostEvaluator> costs_;

  // randomize_layout=false: the generator state of the last reset(seed) (every later reset draws its layout from a
  // copy of it) and the state the env's generator had when the env last used it (to tell a re-seed from a
  // continued stream).
  Rng layout_rng_;
  Rng expected_rng_;

  double last_step_cost_ = 0.0;  // shown by decorate(); 0 after reset
  render::Image vision_image_;   // observation=vision: the last camera image
};

}  // namespace safegym::navigation
