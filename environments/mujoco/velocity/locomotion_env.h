// LocomotionEnv: what the safe velocity tasks share (spec/velocity.md §0): a Gymnasium v4 MuJoCo locomotion robot,
// one per-step cost for moving faster than a threshold. The model is compiled once from its embedded MJCF; reset
// perturbs qpos0 and zero velocities with the robot's reset noise; a step reads the tracked position, writes the
// action to the actuators, takes frame_skip mj_steps and mj_rnePostConstraint without a final mj_forward (the
// references' position lag, §0.2), reads the position again and scores the post-step state.
//
// A robot (one file each: half_cheetah.cc, ...) gives its facts (LocomotionFacts) and, where it differs, which
// position it tracks and what its observation adds after qpos and qvel.
//
// Reward = forward_reward_weight * vx + healthy_reward * [healthy or terminate_when_unhealthy] - ctrl_cost_weight *
// sum(a^2), a the action as given (before clipping), as Gymnasium v4. Cost = 1 if the constrained velocity
// (signed vx, or the xy speed) > velocity_threshold, else 0.
//
// Cameras (locomotion_rendering.cc): "track" follows the torso from the side, "top" from above; the robot turns
// red on a step that cost.
#pragma once

#include <array>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <safegym/env.h>
#include <safegym/model_facts.h>
#include "environments/mujoco/mujoco_simulation.h"
#include "render/mujoco_renderable.h"

namespace safegym::velocity {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// An open (or, with `inclusive`, closed) interval a state value must stay in.
struct HealthyRange {
  double min = -kInf;
  double max = kInf;
};

// The healthy rule (§2.4, §4.4, §5.4, §6.4): every check that is enabled must hold on the post-step state.
struct HealthyRule {
  bool enabled = false;      // false: the robot is always healthy and never terminates
  int z_index = -1;          // qpos index of the height; -1: not checked
  HealthyRange z;
  int angle_index = -1;      // qpos index of the pitch; -1: not checked
  HealthyRange angle;
  double state_range = 0.0;  // > 0: every qpos[2:] and qvel value in (-r, r) (Hopper)
  bool inclusive = false;    // the z range includes its ends (Ant)
  bool require_finite = false;  // qpos and qvel finite (Ant)
};

// Which velocity the cost constrains.
enum class CostVelocity { SignedX, PlanarSpeed };

struct LocomotionFacts {
  const char* name;            // as in the ids: "HalfCheetah"
  std::string_view asset;      // under assets/: "velocity/half_cheetah.xml"
  int frame_skip;
  double forward_reward_weight;
  double ctrl_cost_weight;
  double healthy_reward;       // 0 for robots without a healthy rule
  HealthyRule healthy;
  double reset_noise_scale;
  bool qvel_noise_normal;      // qvel += scale * N(0, 1) (HalfCheetah, Ant), else U(-scale, scale)
  int tracked_coordinates;     // 1: x (planar robots, dropped from the observation), 2: x and y
  double velocity_clip;        // observation clip of qvel (Hopper, Walker2d: 10), else inf
  std::array<double, 2> thresholds;             // v0, v1 (§0.6)
  std::array<CostVelocity, 2> cost_velocity;    // v0, v1
  const char* summary;         // one sentence for the description
  // The observation slices after qpos and qvel (offsets relative to their start), for the compiled model and the
  // env's parameters; nullptr: none.
  std::vector<ObsSlice> (*extra_layout)(const mjModel& model, const EnvSpec& spec) = nullptr;
};

// The settings of one env: the facts adjusted by its parameters.
struct LocomotionSettings {
  double forward_reward_weight;
  double ctrl_cost_weight;
  double healthy_reward;
  bool terminate_when_unhealthy = true;
  HealthyRule healthy;
  double reset_noise_scale;
  bool exclude_current_positions = true;
  double velocity_threshold;
  CostVelocity cost_velocity;
};

// The compiled model, a base of LocomotionEnv listed before Env so that the observation space can be read from it.
struct LocomotionModel {
  explicit LocomotionModel(std::string_view asset);
  MujocoSimulation simulation_;
};

class LocomotionEnv : private LocomotionModel,
                      public Env,
                      public render::MujocoRenderable,
                      public ModelFactsProvider {
 public:
  const MujocoSimulation& simulation() const { return simulation_; }
  const LocomotionFacts& facts() const { return facts_; }
  const LocomotionSettings& settings() const { return settings_; }

  // Put the robot in a given state (qpos, qvel of the model's sizes) and mj_forward; for tests and constructed
  // states. Throws std::invalid_argument naming the sizes expected.
  void set_state(std::span<const double> qpos, std::span<const double> qvel);
  // Whether the current state satisfies the healthy rule.
  bool is_healthy() const;

  bool step_physics_only(std::span<const double> action) override;
  ModelFacts model_facts() const override;

 protected:
  LocomotionEnv(const EnvSpec& spec, const LocomotionFacts& facts, const LocomotionSettings& settings);

  const mjData& data() const { return *simulation_.data(); }
  // The tracked position whose change over a step is the robot's velocity: by default qpos[0] and (with two
  // tracked coordinates) qpos[1]; Ant and Humanoid read body positions (lagged, §0.2).
  virtual std::array<double, 2> tracked_position() const;
  // Write the observation entries after qpos and qvel (the extra slices). Default: none.
  virtual void write_extra_observation(std::span<double>) const {}
  // A cost the robot subtracts from the reward besides the control cost (Ant's contact cost, info reward_contact
  // as its negative). Default: 0.
  virtual double extra_cost() const { return 0.0; }

  const mjModel& rendered_model() const override { return *simulation_.model(); }
  mjData& rendered_data() override { return *simulation_.data(); }
  std::vector<render::NamedCamera> camera_views() const override;
  int substeps_per_step() const override { return facts_.frame_skip; }
  void decorate(mjvScene& scene) const override;

 private:
  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) final;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) final;
  void write_observation(std::span<double> obs) const;

  LocomotionFacts facts_;
  LocomotionSettings settings_;
  int torso_ = -1;
  double reach_ = 0.0;        // m: the farthest robot geom surface from the torso at qpos0 (the cameras' scale)
  std::size_t excluded_ = 0;  // qpos entries left out of the observation
  struct InfoIndices {
    std::size_t cost, velocity, x_position, y_position, x_velocity, y_velocity, reward_forward, reward_ctrl,
        reward_healthy, reward_contact;
  } info_{};
  double last_step_cost_ = 0.0;  // shown by decorate(); 0 after reset
};

}  // namespace safegym::velocity
