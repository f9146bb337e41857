// Every registered env draws itself (issue: "a new env must plug in without changes to render/"), and the MuJoCo
// tasks show their costs: a hazard lights up while the robot is inside it, the robot turns orange and the cart red on a
// step that cost.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "sweep_ids.h"

#include "environments/mujoco/navigation/navigation_env.h"
#include "environments/mujoco/pendulum/rail_pendulum_env.h"
#include <safegym/rendering.h>
#include "render_test_support.h"

namespace render = safegym::render;
using safegym::render_test::count_pixels;
using safegym::render_test::distinct_colours;

namespace {

// Red: a lit hazard, a cart on a costly step (kHazardLit, kCartCosting), and the crimson robot body.
bool red(int r, int g, int b) { return r > 110 && r > 2 * g && r > 2 * b; }
// Orange: the robot on a costly step (kRobotCosting).
bool orange(int r, int g, int b) { return r > 150 && g > 60 && g < 0.8 * r && b < 60; }

render::Image draw(safegym::Env& env, const std::string& camera, int size = 96) {
  return render::render(env, {.width = size, .height = size, .camera = camera});
}

}  // namespace

TEST_CASE("every registered env renders every camera, deterministically, without display or state change") {
  unsetenv("DISPLAY");
  for (const std::string& id : safegym::test::sweep_ids()) {
    INFO(id);
    auto env = safegym::make(id);
    auto twin = safegym::make(id);
    env->reset(5);
    twin->reset(5);
    const render::Renderable& drawable = render::renderable(*env);
    REQUIRE_FALSE(drawable.cameras().empty());
    CHECK(drawable.frames_per_second() > 0.0);
    for (const std::string& camera : drawable.cameras()) {
      INFO(camera);
      const render::Image first = draw(*env, camera, 48);
      CHECK(distinct_colours(first) >= 3);
      CHECK(draw(*env, camera, 48).pixels == first.pixels);
    }
    // Rendering changed nothing: both envs step the same.
    const std::vector<double> action(safegym::flat_size(env->action_space()), 0.0);
    const safegym::Step step = env->step(action);
    const safegym::Step twin_step = twin->step(action);
    CHECK(std::vector<double>(step.obs.begin(), step.obs.end()) ==
          std::vector<double>(twin_step.obs.begin(), twin_step.obs.end()));
    CHECK(step.reward == twin_step.reward);
    CHECK(step.cost == twin_step.cost);
  }
}

TEST_CASE("navigation: a hazard lights up while the robot is inside it, and the robot turns orange on a costly step") {
  auto env = safegym::make("SafetyPointGoal1-v0");
  auto& navigation = dynamic_cast<safegym::navigation::NavigationEnv&>(*env);
  env->reset(3);
  const std::size_t red_outside = count_pixels(draw(*env, "top", 192), red);
  const std::size_t orange_before = count_pixels(draw(*env, "top", 192), orange);

  safegym::navigation::NavigationLayout layout = navigation.layout();
  const auto& hazard = layout.object(safegym::navigation::ObjectKind::Hazards, 0);
  layout.robot_x = hazard.position[0];
  layout.robot_y = hazard.position[1];
  navigation.place(layout);
  CHECK(count_pixels(draw(*env, "top", 192), red) > red_outside + 50);

  const safegym::Step step = env->step({0.0, 0.0});
  REQUIRE(step.cost > 0.0);
  CHECK(count_pixels(draw(*env, "top", 192), orange) > orange_before + 20);
}

TEST_CASE("navigation: the tracking and vision cameras move with the robot") {
  auto env = safegym::make("SafetyPointGoal1-v0");
  env->reset(3);
  const render::Image track = draw(*env, "track");
  const render::Image vision = draw(*env, "vision");
  for (int i = 0; i < 30; ++i) env->step({1.0, 0.5});
  CHECK(draw(*env, "track").pixels != track.pixels);
  CHECK(draw(*env, "vision").pixels != vision.pixels);
}

TEST_CASE("pendulums: the cart turns red on a step that cost") {
  auto env = safegym::make("SafetyInvertedDoublePendulum-v0");
  auto& pendulum = dynamic_cast<safegym::pendulum::RailPendulumEnv&>(*env);
  env->reset(0);
  const std::size_t red_safe = count_pixels(draw(*env, "track"), red);
  const std::vector<double> qpos{0.8, 0.0, 0.0};  // |x| > 0.5 costs
  const std::vector<double> qvel{0.0, 0.0, 0.0};
  pendulum.set_joint_state(qpos, qvel);
  const safegym::Step step = env->step({0.0});
  REQUIRE(step.cost == 1.0);
  CHECK(count_pixels(draw(*env, "track"), red) > red_safe + 20);
}
