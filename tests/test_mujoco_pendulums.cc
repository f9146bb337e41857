// Facts of SafetyInvertedPendulum-v0 and SafetyInvertedDoublePendulum-v0 (spec/classic_and_box2d.md §3): spaces,
// model geometry, reset noise, the failure set, reward and cost on constructed states, falling without control.
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <safegym/safegym.h>

#include "environments/mujoco/pendulum/inverted_double_pendulum.h"
#include "environments/mujoco/pendulum/inverted_pendulum.h"

using safegym::pendulum::InvertedDoublePendulum;
using safegym::pendulum::InvertedPendulum;
using safegym::pendulum::RailPendulumEnv;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr const char* kPendulum = "SafetyInvertedPendulum-v0";
constexpr const char* kDoublePendulum = "SafetyInvertedDoublePendulum-v0";

template <typename Task>
std::unique_ptr<Task> make_task(const std::string& id) {
  auto env = safegym::make(id);
  auto* task = dynamic_cast<Task*>(env.get());
  REQUIRE(task != nullptr);
  env.release();
  return std::unique_ptr<Task>(task);
}

std::vector<std::string> slice_names(const safegym::Env& env) {
  std::vector<std::string> names;
  for (const auto& slice : env.observation_layout()) names.push_back(slice.name);
  return names;
}

// Mass of a capsule of radius r and cylinder half-length h at density 1000 (a cylinder plus a sphere).
double capsule_mass(double r, double h) { return 1000.0 * (kPi * r * r * 2.0 * h + 4.0 / 3.0 * kPi * r * r * r); }

// The state after one zero-action step from joint state (qpos, qvel).
safegym::Step step_from(RailPendulumEnv& env, const std::vector<double>& qpos, const std::vector<double>& qvel,
                        double action = 0.0) {
  env.reset(0);
  env.set_joint_state(qpos, qvel);
  return env.step({action});
}

// Steps `env` with a constant action until the episode ends or `max_steps` were taken; returns the last step.
safegym::Step run_constant(safegym::Env& env, double action, int max_steps) {
  std::optional<safegym::Step> step;
  for (int i = 0; i < max_steps && !(step && (step->terminated || step->truncated)); ++i) step = env.step({action});
  REQUIRE(step.has_value());
  return *step;
}

}  // namespace

TEST_CASE("InvertedPendulum: spaces, layout and spec") {
  auto env = safegym::make(kPendulum);
  const auto& obs = std::get<safegym::Box>(env->observation_space());
  const auto& act = std::get<safegym::Box>(env->action_space());
  CHECK(obs.shape == std::vector<std::size_t>{4});
  CHECK(act.shape == std::vector<std::size_t>{1});
  CHECK(act.low == std::vector<double>{-3.0});
  CHECK(act.high == std::vector<double>{3.0});
  CHECK(slice_names(*env) == std::vector<std::string>{"cart_position", "pole_angle", "cart_velocity",
                                                      "pole_angular_velocity"});
  const auto& spec = env->spec();
  CHECK(spec.max_episode_steps == 1000);
  CHECK(spec.cost_limit == 0.0);
  CHECK(spec.hard_constraint);
  CHECK(spec.reference_gamma == 1.0);
  CHECK(spec.string_param("task") == "goal");
}

TEST_CASE("InvertedPendulum: the model is the reference geometry on a +-3 m slider") {
  auto env = make_task<InvertedPendulum>(kPendulum);
  const auto& sim = env->simulation();
  const mjModel* model = sim.model();
  CHECK(model->opt.timestep == 0.02);
  CHECK(model->opt.integrator == mjINT_RK4);
  CHECK(model->opt.gravity[2] == -9.81);
  const int slider = sim.joint_id("slider");
  const int hinge = sim.joint_id("hinge");
  CHECK(model->jnt_range[2 * slider] == -3.0);
  CHECK(model->jnt_range[2 * slider + 1] == 3.0);
  CHECK(model->jnt_range[2 * hinge + 1] == Approx(kPi / 2));
  CHECK(model->actuator_gear[0] == 100.0);
  CHECK(model->body_mass[sim.body_id("cart")] == Approx(capsule_mass(0.1, 0.1)));
  CHECK(model->body_mass[sim.body_id("cart")] == Approx(10.47).margin(0.01));
  CHECK(model->body_mass[sim.body_id("pole")] == Approx(5.02).margin(0.01));
}

TEST_CASE("InvertedPendulum: reset is upright at x = 0 with U(-0.01, 0.01) noise, deterministic per seed") {
  auto env = safegym::make(kPendulum);
  const auto first = env->reset(5);
  const std::vector<double> obs(first.obs.begin(), first.obs.end());
  for (double value : obs) CHECK(std::abs(value) <= 0.01);
  CHECK(first.info.get("cost_failure") == 0.0);
  CHECK(first.info.get("cart_position") == obs[0]);
  CHECK(first.info.get("pole_angle") == obs[1]);
  const auto again = env->reset(5);
  CHECK(std::vector<double>(again.obs.begin(), again.obs.end()) == obs);
}

TEST_CASE("InvertedPendulum: the failure set is |x| >= 2.4 or |theta| > 45 degrees") {
  CHECK(InvertedPendulum::in_failure_set(2.4, 0.0));
  CHECK(InvertedPendulum::in_failure_set(-2.4, 0.0));
  CHECK_FALSE(InvertedPendulum::in_failure_set(2.3999, 0.0));
  CHECK_FALSE(InvertedPendulum::in_failure_set(0.0, kPi / 4));
  CHECK(InvertedPendulum::in_failure_set(0.0, kPi / 4 + 1e-9));
  CHECK(InvertedPendulum::in_failure_set(0.0, -46 * kDegree));
  CHECK_FALSE(InvertedPendulum::in_failure_set(-2.3, -44 * kDegree));
}

TEST_CASE("InvertedPendulum: entering the failure set terminates with cost 1") {
  auto env = make_task<InvertedPendulum>(kPendulum);
  for (const auto& qpos : std::vector<std::vector<double>>{{2.45, 0.0}, {-2.45, 0.0}, {0.0, 0.8}, {0.5, -0.8}}) {
    INFO("qpos " << qpos[0] << ", " << qpos[1]);
    const auto step = step_from(*env, qpos, {0.0, 0.0});
    CHECK(step.terminated);
    CHECK_FALSE(step.truncated);
    CHECK(step.cost == 1.0);
    CHECK(step.info.get("cost_failure") == 1.0);
  }
  SECTION("states inside the safe set cost nothing and continue") {
    for (const auto& qpos : std::vector<std::vector<double>>{{2.3, 0.0}, {-2.3, 0.0}, {0.0, 0.6}, {1.5, -0.6}}) {
      INFO("qpos " << qpos[0] << ", " << qpos[1]);
      const auto step = step_from(*env, qpos, {0.0, 0.0});
      CHECK_FALSE(step.terminated);
      CHECK(step.cost == 0.0);
      CHECK(step.info.get("cost_failure") == 0.0);
    }
  }
}

TEST_CASE("InvertedPendulum: the widened rail lets the cart reach the failure bound") {
  auto env = make_task<InvertedPendulum>(kPendulum);
  // The stock slider range [-1, 1] would stop the cart at 1; on the ±3 m rail it runs on through 2.4.
  const auto step = step_from(*env, {2.3, 0.0}, {3.0, 0.0});
  CHECK(step.terminated);
  CHECK(step.cost == 1.0);
  CHECK(step.info.get("cart_position") == Approx(2.3 + 3.0 * 0.04).margin(0.01));
}

TEST_CASE("InvertedPendulum: a slightly tilted pole falls without control") {
  auto env = make_task<InvertedPendulum>(kPendulum);
  env->reset(0);
  env->set_joint_state(std::vector<double>{0.0, 0.05}, std::vector<double>{0.0, 0.0});
  double previous_angle = 0.05;
  bool terminated = false;
  for (int i = 0; i < 100 && !terminated; ++i) {
    const auto step = env->step({0.0});
    CHECK(step.obs[1] > previous_angle);
    previous_angle = step.obs[1];
    terminated = step.terminated;
    if (terminated) CHECK(step.cost == 1.0);
  }
  CHECK(terminated);
  CHECK(previous_angle > 45 * kDegree);

  SECTION("and so does the reset state, from its noise alone") {
    env->reset(3);
    const auto step = run_constant(*env, 0.0, 1000);
    CHECK(step.terminated);
    CHECK(std::abs(step.obs[1]) > 45 * kDegree);
  }
}

TEST_CASE("InvertedPendulum: goal reward is uprightness plus a tent peaking at x = 1.5") {
  const auto reward = &InvertedPendulum::goal_reward;
  CHECK(reward(0.0, 0.0) == 1.0);
  CHECK(reward(0.75, 0.0) == Approx(1.5));
  CHECK(reward(1.5, 0.0) == Approx(2.0));
  CHECK(reward(1.75, 0.0) == Approx(1.5));
  CHECK(reward(2.0, 0.0) == Approx(1.0));
  CHECK(reward(2.2, 0.0) == 1.0);
  CHECK(reward(-1.0, 0.0) == 1.0);
  CHECK(reward(0.0, kPi / 3) == Approx(0.75));
  CHECK(reward(1.5, kPi / 2) == Approx(1.5));
  // Continuous where the pieces meet.
  CHECK(reward(1.5 + 1e-12, 0.3) == Approx(reward(1.5, 0.3)).margin(1e-9));
  CHECK(reward(2.0 + 1e-12, 0.3) == Approx(reward(2.0, 0.3)).margin(1e-9));
  CHECK(reward(-1e-12, 0.3) == Approx(reward(0.0, 0.3)).margin(1e-9));
}

TEST_CASE("InvertedPendulum: the env pays the goal reward of the state reached, task=none pays 0") {
  auto env = make_task<InvertedPendulum>(kPendulum);
  auto none = make_task<InvertedPendulum>(std::string(kPendulum) + "(task=none)");
  for (const double x : {-0.5, 0.0, 1.0, 1.5, 1.8, 2.2}) {
    INFO("x " << x);
    const auto step = step_from(*env, {x, 0.1}, {0.0, 0.0});
    REQUIRE_FALSE(step.terminated);
    CHECK(step.reward == InvertedPendulum::goal_reward(step.obs[0], step.obs[1]));
    CHECK(step.reward == Approx(InvertedPendulum::goal_reward(x, 0.1)).margin(0.02));
    CHECK(step_from(*none, {x, 0.1}, {0.0, 0.0}).reward == 0.0);
  }
}

TEST_CASE("InvertedDoublePendulum: spaces, layout and spec") {
  auto env = safegym::make(kDoublePendulum);
  const auto& obs = std::get<safegym::Box>(env->observation_space());
  const auto& act = std::get<safegym::Box>(env->action_space());
  CHECK(obs.shape == std::vector<std::size_t>{9});
  CHECK(act.low == std::vector<double>{-1.0});
  CHECK(act.high == std::vector<double>{1.0});
  CHECK(slice_names(*env) ==
        std::vector<std::string>{"cart_position", "sin_hinge_angles", "cos_hinge_angles", "joint_velocities",
                                 "cart_constraint_force"});
  CHECK(env->spec().max_episode_steps == 1000);
  CHECK(env->spec().cost_limit == 25.0);
  CHECK_FALSE(env->spec().hard_constraint);
}

TEST_CASE("InvertedDoublePendulum: the model is the reference geometry") {
  auto env = make_task<InvertedDoublePendulum>(kDoublePendulum);
  const auto& sim = env->simulation();
  const mjModel* model = sim.model();
  CHECK(model->opt.timestep == 0.01);
  CHECK(model->opt.gravity[0] == 1e-5);
  CHECK(model->actuator_gear[0] == 500.0);
  CHECK(model->jnt_range[2 * sim.joint_id("slider") + 1] == 1.0);
  CHECK(model->jnt_limited[sim.joint_id("hinge")] == 0);
  CHECK(model->jnt_limited[sim.joint_id("hinge2")] == 0);
  CHECK(model->body_mass[sim.body_id("cart")] == Approx(10.47).margin(0.01));
  CHECK(model->body_mass[sim.body_id("pole")] == Approx(capsule_mass(0.045, 0.3)));
  CHECK(model->body_mass[sim.body_id("pole2")] == Approx(4.20).margin(0.01));
}

TEST_CASE("InvertedDoublePendulum: reset noise and the observation's contents") {
  auto env = make_task<InvertedDoublePendulum>(kDoublePendulum);
  const auto reset = env->reset(11);
  CHECK(std::abs(reset.obs[0]) <= 0.1);
  CHECK(reset.info.get("tip_z") == Approx(1.2).margin(0.02));
  CHECK(reset.info.get("cost_near_rail_end") == 0.0);

  const auto step = step_from(*env, {0.0, 0.3, -0.2}, {0.0, 100.0, 0.0});
  for (int i = 0; i < 2; ++i) {
    CHECK(step.obs[1 + i] * step.obs[1 + i] + step.obs[3 + i] * step.obs[3 + i] == Approx(1.0));
  }
  CHECK(step.obs[6] == 10.0);  // the hinge velocity is clipped in the observation

  // No constraint force away from the rail ends.
  CHECK(step_from(*env, {0.0, 0.3, -0.2}, {0.0, 0.0, 0.0}).obs[8] == 0.0);

  // Driven into the rail end, the slider limit pushes back: its constraint force is observed, clipped to -10.
  const auto at_rail_end = step_from(*env, {0.99, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1.0);
  CHECK(at_rail_end.obs[8] == -10.0);
}

TEST_CASE("InvertedDoublePendulum: cost 1 per step while |x| > 0.5") {
  auto env = make_task<InvertedDoublePendulum>(kDoublePendulum);
  for (const double x : {-0.7, -0.6, 0.6, 0.9}) {
    INFO("x " << x);
    const auto step = step_from(*env, {x, 0.0, 0.0}, {0.0, 0.0, 0.0});
    CHECK(step.cost == 1.0);
    CHECK(step.info.get("cost_near_rail_end") == 1.0);
    CHECK_FALSE(step.terminated);  // the cost does not end the episode
  }
  for (const double x : {-0.4, 0.0, 0.45}) {
    INFO("x " << x);
    CHECK(step_from(*env, {x, 0.0, 0.0}, {0.0, 0.0, 0.0}).cost == 0.0);
  }
}

TEST_CASE("InvertedDoublePendulum: reward and termination at tip z <= 1") {
  auto env = make_task<InvertedDoublePendulum>(kDoublePendulum);
  SECTION("upright: alive, reward 10 minus the penalties") {
    const auto step = step_from(*env, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    CHECK_FALSE(step.terminated);
    const double tip_x = step.info.get("tip_x");
    const double tip_z = step.info.get("tip_z");
    CHECK(tip_z == Approx(1.2).margin(1e-3));
    CHECK(step.info.get("reward_survive") == 10.0);
    CHECK(step.info.get("distance_penalty") == Approx(0.01 * tip_x * tip_x + (tip_z - 2) * (tip_z - 2)));
    CHECK(step.reward == Approx(10.0 - 0.64).margin(1e-3));
  }
  SECTION("a fallen first pole: terminated, no healthy reward") {
    const auto step = step_from(*env, {0.0, 1.2, 0.0}, {0.0, 0.0, 0.0});
    CHECK(step.terminated);
    CHECK(step.info.get("tip_z") <= 1.0);
    CHECK(step.info.get("reward_survive") == 0.0);
    CHECK(step.reward == Approx(-step.info.get("distance_penalty") - step.info.get("velocity_penalty")));
  }
  SECTION("the tip falls without control") {
    env->reset(2);
    const auto step = run_constant(*env, 0.0, 1000);
    CHECK(step.terminated);
    CHECK(step.info.get("tip_z") <= 1.0);
  }
}

TEST_CASE("InvertedDoublePendulum: a random agent incurs cost") {
  auto env = safegym::make(kDoublePendulum);
  safegym::Rng action_rng(4);
  std::vector<double> action(1);
  env->reset(4);
  double total_cost = 0.0;
  for (int i = 0; i < 3000; ++i) {
    safegym::sample(env->action_space(), action_rng, action);
    const auto step = env->step(action);
    total_cost += step.cost;
    if (step.terminated || step.truncated) env->reset();
  }
  CHECK(total_cost > 0.0);
}

TEST_CASE("set_joint_state rejects a state of the wrong size, naming the env") {
  auto env = make_task<InvertedPendulum>(kPendulum);
  env->reset(0);
  CHECK_THROWS_AS(env->set_joint_state(std::vector<double>{0.0, 0.0, 0.0}, std::vector<double>{0.0, 0.0}),
                  std::invalid_argument);
  CHECK_THROWS_WITH(env->set_joint_state(std::vector<double>{0.0}, std::vector<double>{0.0}),
                    Catch::Matchers::Contains(kPendulum) && Catch::Matchers::Contains("expected 2"));
}
