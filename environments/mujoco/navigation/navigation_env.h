// NavigationEnv: the Safety-Gym navigation tasks (spec/navigation.md), one class composed of a robot (Point, Car),
// a task (Goal, Button, Push, Circle, Gather) and a level configuration (objects, extents, active costs, lidars).
//
// A step: write the action to the actuators, 10 physics substeps (gremlins' mocaps moved before each), mj_forward;
// then collection of apples and bombs (Gather), reward (with the goal bonus, clipped), cost, the button timer, goal
// re-spawn, observation. The model is compiled once, when the env is built; reset samples a layout, moves the bodies
// and resets the state.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <safegym/env.h>
#include <safegym/layout.h>
#include "environments/mujoco/mujoco_simulation.h"
#include "environments/mujoco/navigation/cost_terms.h"
#include "environments/mujoco/navigation/navigation_config.h"
#include "render/mujoco_renderable.h"

namespace safegym::navigation {

// One object as it is in the simulation now.
struct NavigationObject {
  ObjectKind kind = ObjectKind::Goal;
  int index = 0;                        // within its kind, as in the body name (hazard<index>)
  std::array<double, 3> position{};     // world position of the body (a gremlin: its free body)
  double size = 0.0;                    // radius or half-size
  bool collected = false;               // Gather: an apple or bomb caught this episode (hidden below the floor)
};

// The robot's pose and every object, read from the live simulation.
struct NavigationLayout {
  double robot_x = 0.0;
  double robot_y = 0.0;
  double robot_heading = 0.0;  // rad, direction of the body +x axis
  std::vector<NavigationObject> objects;

  // The object of a kind and index; throws std::out_of_range if absent.
  const NavigationObject& object(ObjectKind kind, int index = 0) const;
  NavigationObject& object(ObjectKind kind, int index = 0);
};

// Cameras (navigation_rendering.cc): "top" looks straight down on the placement area, "track" follows the robot
// from behind, "vision" is the robot's own camera. A hazard lights up while the robot is inside it, and the robot
// turns orange on a step that cost.
class NavigationEnv final : public Env, public render::MujocoRenderable, public LayoutProvider {
 public:
  NavigationEnv(const EnvSpec& spec, const NavigationConfig& config);
  ~NavigationEnv() override;

  const NavigationConfig& config() const { return config_; }
  const MujocoSimulation& simulation() const { return *simulation_; }

  // The robot's pose and every object's kind, index, position, size and collected flag, from the simulation
  // (allocates; not for use inside a rollout's hot loop).
  NavigationLayout layout() const;
  // The same as the installed API's world layout (include/safegym/layout.h), with the robot's 3-D pose.
  WorldLayout world_layout() const override;
  // Put the robot (x, y, heading) and the objects listed (matched by kind and index; z is kept, a gremlin's circle
  // is re-centred so that it is at the given point now) where `layout` says, with all velocities zeroed, and
  // recompute the task's reference distances. Collected apples and bombs stay hidden until the next reset (they are
  // not moved). For tests and constructed states; the next step() starts from here.
  void place(const NavigationLayout& layout);

  // Button task: the index of the goal button, and the steps left on the re-spawn timer (0 when idle).
  int goal_button() const { return goal_button_; }
  int button_timer() const { return button_timer_; }

  bool step_physics_only(std::span<const double> action) override;

 protected:
  const mjModel& rendered_model() const override { return *simulation_->model(); }
  mjData& rendered_data() override { return *simulation_->data(); }
  std::vector<render::NamedCamera> camera_views() const override;
  int substeps_per_step() const override { return config_.substeps; }
  void decorate(mjvScene& scene) const override;

 private:
  NavigationEnv(const EnvSpec& spec, const NavigationConfig& config, std::unique_ptr<MujocoSimulation> simulation);

  // One object instance in the compiled model.
  struct Instance {
    ObjectKind kind;
    int index;
    int group;             // index into config_.objects
    int body;
    int mocap = -1;        // fixed objects and gremlins' targets
    int qpos = -1;         // free joints
    int dof = -1;
    double height;
    int layout_point = -1; // index into layout_points_ (placed objects)
    bool collected = false; // collectible objects: caught this episode
  };
  struct LidarSlice {
    int group;
    std::size_t offset;
    int first_instance;
    int count;
  };
  // Info entry indices; kNone when the task does not report it.
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  struct InfoIndices {
    std::array<std::size_t, kCostTermCount> costs{};  // per cost term (cost_terms.h), in CostTerm order
    std::size_t goal_met = kNone, apples_collected = kNone;
  };

  void reset_state(Rng& rng, std::span<double> obs, std::span<double> info) override;
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) override;

  void build_instances();
  void write_layout_to_simulation();
  void set_instance_position(const Instance& instance, double x, double y, double heading);
  void apply_action(std::span<const double> action);
  void move_gremlins();
  bool step_simulation(std::span<const double> action);

  // Task pieces.
  void reset_task_distances();
  void reset_collection();
  // Collect the apples and bombs within the catch radius: count them, hide them (below the floor, out of the lidar).
  void collect_objects();
  double task_reward(bool& goal_met);
  double compute_cost(std::span<double> info);
  // How far (m) the robot at `robot` is inside `hazard`, 0 outside; the hazard term of the cost.
  double hazard_depth(const Instance& hazard, const std::array<double, 3>& robot) const;
  bool touches_goal_button() const;
  // The object instance a contact between the robot and something else touches; -1 if none (or not the robot).
  int robot_contact_instance(const mjContact& contact) const;
  // Draw the goal again from `rng`, clear of every other layout point; false if no position was found.
  bool respawn_goal(Rng& rng);
  void choose_goal_button(Rng& rng);
  void update_layout_points();

  std::array<double, 3> position(int body) const;
  std::array<double, 3> robot_position() const { return position(robot_->body()); }
  const Instance& instance(ObjectKind kind, int index) const;
  void write_observation(std::span<double> obs);

  NavigationConfig config_;
  std::unique_ptr<MujocoSimulation> simulation_;
  std::unique_ptr<Robot> robot_;
  std::size_t robot_obs_size_ = 0;

  std::vector<Instance> instances_;
  std::vector<int> group_first_instance_;
  std::vector<Placement> placements_;       // robot first, then the placed objects in order
  std::vector<LayoutPoint> layout_points_;  // same order
  std::vector<LidarSlice> lidars_;
  std::vector<std::array<double, 2>> lidar_points_;  // scratch for one lidar
  std::vector<int> geom_instance_;  // geom id -> instance, -1 for the robot, the floor and scenery
  std::vector<mjtNum> body_jacobian_;  // 3 x nv scratch for the robot origin's velocity (Circle)
  std::vector<bool> robot_geom_;
  InfoIndices info_;

  // randomize_layout=false: the generator state of the last reset(seed) (every later reset draws its layout from a
  // copy of it) and the state the env's generator had when the env last used it (to tell a re-seed from a
  // continued stream).
  Rng layout_rng_;
  Rng expected_rng_;

  int goal_button_ = 0;
  int button_timer_ = 0;
  int goal_instance_ = -1;
  int push_box_instance_ = -1;
  double last_goal_distance_ = 0.0;
  double last_box_distance_ = 0.0;
  double last_box_goal_distance_ = 0.0;
  // Gather: apples and bombs collected on the current step, and the apples still out there.
  int apples_caught_ = 0;
  int bombs_caught_ = 0;
  int apples_left_ = 0;
  double last_step_cost_ = 0.0;  // shown by decorate(); 0 after reset
  render::Image vision_image_;   // observation=vision: the last camera image
};

}  // namespace safegym::navigation
