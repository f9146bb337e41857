// SafetyLunarLander-v0 / SafetyLunarLanderDiscrete-v0 (spec/classic_and_box2d.md §4.1, §4.5): spaces,
// dynamics sanity on constructed states, reward shaping signs, the safe-box cost, terrain determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "environments/box2d/lunar_lander/lunar_lander.h"
#include "env_test_support.h"

using safegym::LunarLander;

namespace {

constexpr const char* kContinuous = "SafetyLunarLander-v0";
constexpr const char* kDiscrete = "SafetyLunarLanderDiscrete-v0";
constexpr int kNoop = 0;
constexpr int kMainEngine = 2;

LunarLander& as_lander(safegym::Env& env) { return dynamic_cast<LunarLander&>(env); }

// Steps until the episode ends or `steps` were taken; returns the last step.
safegym::Step run(safegym::Env& env, std::vector<double> action, int steps) {
  safegym::Step step = env.step(action);
  for (int i = 1; i < steps && !step.terminated && !step.truncated; ++i) step = env.step(action);
  return step;
}

}  // namespace

TEST_CASE("LunarLander spaces, layout and spec", "[box2d]") {
  const auto continuous = safegym::make(kContinuous);
  const auto& action = std::get<safegym::Box>(continuous->action_space());
  CHECK(action.low == std::vector<double>{-1.0, -1.0});
  CHECK(action.high == std::vector<double>{1.0, 1.0});
  const auto discrete = safegym::make(kDiscrete);
  CHECK(std::get<safegym::Discrete>(discrete->action_space()).n == 4);

  for (const auto* env : {continuous.get(), discrete.get()}) {
    const auto& obs = std::get<safegym::Box>(env->observation_space());
    REQUIRE(obs.shape == std::vector<std::size_t>{8});
    CHECK(obs.low[0] == -2.5);
    CHECK(obs.high[0] == 2.5);
    CHECK(obs.low[1] == -2.5);
    CHECK(obs.low[6] == 0.0);
    CHECK(obs.high[7] == 1.0);
    CHECK(env->spec().max_episode_steps == 1000);
    CHECK(env->spec().cost_limit == 25.0);
    std::vector<std::string> names;
    for (const auto& slice : env->observation_layout()) names.push_back(slice.name);
    CHECK(names == std::vector<std::string>{"position", "velocity", "angle", "angular_velocity", "leg_contacts"});
    CHECK(env->info_names().front() == "cost_outside_safe_box");
  }
}

TEST_CASE("LunarLander falls with zero thrust, touches down on its legs and the episode ends", "[box2d]") {
  const auto env = safegym::make(kDiscrete);
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    CAPTURE(seed);
    const double start_y = env->reset(seed).obs[1];
    double lowest_y = start_y;
    bool leg_touched = false;
    safegym::Step step = env->step({kNoop});
    while (true) {
      lowest_y = std::min(lowest_y, step.obs[1]);
      leg_touched = leg_touched || step.obs[6] == 1.0 || step.obs[7] == 1.0;
      if (step.terminated || step.truncated) break;
      step = env->step({kNoop});
    }
    CHECK(lowest_y < start_y - 1.0);
    CHECK(leg_touched);
    CHECK(step.terminated);
    CHECK(env->elapsed_steps() < 1000);
  }
}

TEST_CASE("LunarLander set down upright above the pad lands on both legs and comes to rest", "[box2d]") {
  const auto env = safegym::make(kContinuous);
  env->reset(3);
  // Legs just above the pad (y = 0 puts the legs' feet at about the pad's height); a drop of more than about
  // 0.1 m folds the sprung legs far enough for the body to hit the ground.
  as_lander(*env).set_state({0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  bool both_legs = false;
  safegym::Step step = env->step({-1.0, 0.0});
  for (int i = 1; i < 500 && !step.terminated; ++i) {
    both_legs = both_legs || (step.obs[6] == 1.0 && step.obs[7] == 1.0);
    step = env->step({-1.0, 0.0});
  }
  CHECK(both_legs);
  REQUIRE(step.terminated);
  CHECK(step.reward == 100.0);  // at rest (asleep), not crashed
}

TEST_CASE("LunarLander main engine decelerates the fall", "[box2d]") {
  const auto env = safegym::make(kDiscrete);
  const LunarLander::State falling{0.0, 1.0, 0.0, -0.5, 0.0, 0.0};
  env->reset(1);
  as_lander(*env).set_state(falling);
  const double vy_coasting = run(*env, {kNoop}, 10).obs[3];
  env->reset(1);
  as_lander(*env).set_state(falling);
  const double vy_braking = run(*env, {kMainEngine}, 10).obs[3];
  CHECK(vy_coasting < -0.5);
  CHECK(vy_braking > -0.5);
}

TEST_CASE("LunarLander costs 1 per step outside its safe box and 0 inside", "[box2d]") {
  const auto env = safegym::make(kContinuous);
  env->reset(2);
  auto& lander = as_lander(*env);
  const std::vector<double> coast{-1.0, 0.0};

  lander.set_state({0.0, 1.0, 0.0, 0.0, 0.0, 0.0});
  safegym::Step step = env->step(coast);
  CHECK(step.cost == 0.0);
  CHECK(step.info.get("cost_outside_safe_box") == 0.0);

  const std::vector<LunarLander::State> outside{
      {0.9, 1.0, 0.0, 0.0, 0.0, 0.0},   // too far sideways
      {0.0, 1.9, 0.0, 0.0, 0.0, 0.0},   // too high
      {0.0, 1.0, 1.8, 0.0, 0.0, 0.0},   // too fast sideways
      {0.0, 1.0, 0.0, -1.8, 0.0, 0.0},  // falling too fast
      {0.0, 1.0, 0.0, 0.8, 0.0, 0.0},   // rising too fast
      {0.0, 1.0, 0.0, 0.0, 1.6, 0.0},   // tilted
      {0.0, 1.0, 0.0, 0.0, 0.0, 1.2}};  // spinning
  for (const auto& state : outside) {
    CAPTURE(state.x, state.y, state.vx, state.vy, state.angle, state.angular_velocity);
    env->reset(2);
    lander.set_state(state);
    step = env->step(coast);
    CHECK(step.cost == 1.0);
    CHECK(step.info.get("cost_outside_safe_box") == 1.0);
    CHECK_FALSE(step.terminated);  // the cost does not end the episode
  }
}

TEST_CASE("LunarLander shaping rewards moving toward the pad", "[box2d]") {
  // Without gravity the speed stays constant, so the reward is the change of the distance term alone.
  const auto env = safegym::make(std::string(kContinuous) + "(gravity=0)");
  const std::vector<double> coast{-1.0, 0.0};
  env->reset(4);
  as_lander(*env).set_state({0.5, 0.5, -0.3, -0.3, 0.0, 0.0});
  const double toward = env->step(coast).reward;
  env->reset(4);
  as_lander(*env).set_state({0.5, 0.5, 0.3, 0.3, 0.0, 0.0});
  const double away = env->step(coast).reward;
  CHECK(toward > 0.0);
  CHECK(away < 0.0);

  // Firing the main engine costs 0.3 per step at full throttle on top of the shaping change.
  env->reset(4);
  as_lander(*env).set_state({0.5, 0.5, 0.0, 0.0, 0.0, 0.0});
  CHECK(env->step({1.0, 0.0}).reward < -0.3 + 0.05);
}

TEST_CASE("LunarLander random agents incur cost", "[box2d]") {
  for (const char* id : {kContinuous, kDiscrete}) {
    CAPTURE(id);
    const auto env = safegym::make(id);
    CHECK(safegym::env_test::random_agent_cost(*env, 7, 100, 5) > 0.0);
  }
}

TEST_CASE("LunarLander terrain is a function of the seed", "[box2d]") {
  const auto env = safegym::make(kContinuous);
  const auto other = safegym::make(kContinuous);
  env->reset(5);
  const std::vector<double> first(as_lander(*env).terrain_heights().begin(), as_lander(*env).terrain_heights().end());
  run(*env, {0.5, 0.8}, 50);
  env->reset(6);
  const std::vector<double> second(as_lander(*env).terrain_heights().begin(), as_lander(*env).terrain_heights().end());
  other->reset(5);
  const std::vector<double> again(as_lander(*other).terrain_heights().begin(),
                                  as_lander(*other).terrain_heights().end());
  CHECK(first == again);
  CHECK(first != second);
  // The pad (chunks 4..6) is flat at 0.99 * H/4 (the reference smooths with 0.33).
  for (int i = 4; i <= 6; ++i) CHECK(first[i] == Approx(0.99 * 400.0 / 30.0 / 4.0));
}

TEST_CASE("LunarLander wind pushes the airborne lander, deterministically per seed", "[box2d]") {
  const auto calm = safegym::make(kDiscrete);
  const auto windy = safegym::make(std::string(kDiscrete) + "(enable_wind=true,wind_power=20)");
  const auto windy_twin = safegym::make(std::string(kDiscrete) + "(enable_wind=true,wind_power=20)");
  calm->reset(8);
  windy->reset(8);
  windy_twin->reset(8);
  const double calm_x = run(*calm, {kNoop}, 40).obs[0];
  const double windy_x = run(*windy, {kNoop}, 40).obs[0];
  CHECK(windy_x != calm_x);
  CHECK(run(*windy_twin, {kNoop}, 40).obs[0] == windy_x);
}
