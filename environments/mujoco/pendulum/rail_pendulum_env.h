// RailPendulumEnv: what the MuJoCo cart-pole tasks share (spec/classic_and_box2d.md §3): a cart on a slide joint
// along x, pushed by one force motor, carrying hinged poles. The model is compiled once from its embedded MJCF;
// reset perturbs the rest state (every joint at 0, at rest) with Gymnasium's reset noise; one env step writes the
// action to the motor and takes `frame_skip` MuJoCo steps. A task adds its observation, reward, cost and termination.
// Cameras (rail_pendulum_rendering.cc): "track" follows the cart from the side, "rail" shows the whole slider range;
// the cart turns red on a step that cost.
#pragma once

#include <span>
#include <string_view>

#include <safegym/env.h>
#include <safegym/model_facts.h>
#include "environments/mujoco/mujoco_simulation.h"
#include "render/mujoco_renderable.h"

namespace safegym::pendulum {

class RailPendulumEnv : public Env, public render::MujocoRenderable, public ModelFactsProvider {
 public:
  // How reset perturbs the rest state: qpos += U(-qpos_half_width, qpos_half_width) per joint, then
  // qvel += U(-qvel_scale, qvel_scale), or qvel_scale * N(0, 1) when `qvel_normal`.
  struct ResetNoise {
    double qpos_half_width = 0.0;
    double qvel_scale = 0.0;
    bool qvel_normal = false;
  };
  struct Physics {
    std::string_view asset;  // the MJCF, a path under assets/
    int frame_skip = 1;      // MuJoCo steps per env step
    ResetNoise reset_noise;
  };

  const MujocoSimulation& simulation() const { return simulation_; }

  // Put the joints in a given state, for tests and constructed states: qpos and qvel in the model's joint order
  // (slider in m and m/s, then hinges in rad and rad/s). The next step() starts from here; the observation last
  // returned is not rewritten. Throws std::invalid_argument if a size differs from the model's joint count.
  void set_joint_state(std::span<const double> qpos, std::span<const double> qvel);

  bool step_physics_only(std::span<const double> action) override;
  ModelFacts model_facts() const override;

 protected:
  // `spec.id` names the env in errors; throws std::logic_error if the model is not one motor on 1-dof joints.
  RailPendulumEnv(const EnvSpec& spec, Interface interface, const Physics& physics);

  const mjData& data() const { return *simulation_.data(); }

  const mjModel& rendered_model() const override { return *simulation_.model(); }
  mjData& rendered_data() override { return *simulation_.data(); }
  std::vector<render::NamedCamera> camera_views() const override;
  int substeps_per_step() const override { return physics_.frame_skip; }
  void decorate(mjvScene& scene) const override;

  // Write the observation of the current state and the info entries that describe the state.
  virtual void observe(std::span<double> obs, std::span<double> info) const = 0;
  // The reward, cost and termination of the state just reached, writing their info entries.
  virtual Transition score(std::span<double> info) const = 0;

 private:
  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) final;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) final;
  // Motor command, then frame_skip MuJoCo steps; false if the physics failed.
  bool simulate(double control);

  MujocoSimulation simulation_;
  Physics physics_;
  double last_step_cost_ = 0.0;  // shown by decorate(); 0 after reset
};

}  // namespace safegym::pendulum
