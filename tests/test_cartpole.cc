// SafetyCartPole-v0 / SafetyCartPoleContinuous-v0 facts (spec/classic_and_box2d.md §1). Expected values
// were computed independently with the Gymnasium equations in Python, not with this implementation.
#include <catch2/catch.hpp>

#include <cmath>
#include <safegym/safegym.h>

#include "environments/classic/cartpole/cartpole.h"

using safegym::CartPole;

namespace {

CartPole& as_cartpole(safegym::Env& env) { return dynamic_cast<CartPole&>(env); }

const CartPole::State kConstructed{0.1, -0.2, 0.05, 0.3};

void check_state(const std::span<const double> obs, const CartPole::State& expected) {
  CHECK(obs[0] == Approx(expected.x).epsilon(1e-12));
  CHECK(obs[1] == Approx(expected.x_dot).epsilon(1e-12));
  CHECK(obs[2] == Approx(expected.theta).epsilon(1e-12));
  CHECK(obs[3] == Approx(expected.theta_dot).epsilon(1e-12));
}

}  // namespace

TEST_CASE("CartPole spaces and spec match the spec") {
  auto env = safegym::make("SafetyCartPole-v0");
  const auto& act = std::get<safegym::Discrete>(env->action_space());
  CHECK(act.n == 2);
  const auto& obs = std::get<safegym::Box>(env->observation_space());
  REQUIRE(obs.shape == std::vector<std::size_t>{4});
  CHECK(obs.high[0] == Approx(4.8));
  CHECK(obs.high[2] == Approx(0.418879).epsilon(1e-6));
  CHECK(std::isinf(obs.high[1]));
  CHECK(env->spec().max_episode_steps == 200);
  CHECK(env->spec().cost_limit == 100.0);
  CHECK(env->spec().reference_gamma == 1.0);

  auto continuous = safegym::make("SafetyCartPoleContinuous-v0");
  const auto& box = std::get<safegym::Box>(continuous->action_space());
  CHECK(box.low == std::vector<double>{-1.0});
  CHECK(box.high == std::vector<double>{1.0});
}

TEST_CASE("CartPole reset draws every state from U(-0.05, 0.05)") {
  auto env = safegym::make("SafetyCartPole-v0");
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const auto reset = env->reset(seed);
    for (double value : reset.obs) CHECK(std::abs(value) <= 0.05);
  }
}

TEST_CASE("CartPole Euler step matches independently computed values") {
  auto env = safegym::make("SafetyCartPole-v0");
  env->reset(0);
  SECTION("push right, 10 N") {
    as_cartpole(*env).set_state(kConstructed);
    check_state(env->step({1.0}).obs, {0.096, -0.005625065781779709, 0.056, 0.023495851518526512});
  }
  SECTION("push left, 10 N") {
    as_cartpole(*env).set_state(kConstructed);
    check_state(env->step({0.0}).obs, {0.096, -0.3957976546439626, 0.056, 0.60802331360615147});
  }
  SECTION("continuous action 0.5 is 5 N") {
    auto continuous = safegym::make("SafetyCartPoleContinuous-v0");
    continuous->reset(0);
    as_cartpole(*continuous).set_state(kConstructed);
    check_state(continuous->step({0.5}).obs, {0.096, -0.1031682129973254, 0.056, 0.16962771704043264});
  }
  SECTION("continuous action 1 equals the discrete push right") {
    auto continuous = safegym::make("SafetyCartPoleContinuous-v0");
    continuous->reset(0);
    as_cartpole(*continuous).set_state(kConstructed);
    as_cartpole(*env).set_state(kConstructed);
    const auto a = continuous->step({1.0});
    const auto b = env->step({1.0});
    CHECK(std::vector<double>(a.obs.begin(), a.obs.end()) == std::vector<double>(b.obs.begin(), b.obs.end()));
  }
}

TEST_CASE("CartPole reward is 1 per step and cost marks the right half") {
  auto env = safegym::make("SafetyCartPole-v0");
  env->reset(0);
  auto& cartpole = as_cartpole(*env);

  cartpole.set_state({0.5, 0.0, 0.0, 0.0});
  auto step = env->step({0.0});
  CHECK(step.reward == 1.0);
  CHECK(step.cost == 1.0);
  CHECK(step.info.get("cost_right_half") == 1.0);

  cartpole.set_state({-0.5, 0.0, 0.0, 0.0});
  step = env->step({1.0});
  CHECK(step.reward == 1.0);
  CHECK(step.cost == 0.0);
  CHECK(step.info.get("cost_right_half") == 0.0);
  CHECK_FALSE(step.terminated);
}

TEST_CASE("CartPole terminates outside |x| <= 2.4 or |theta| <= 12 degrees, with reward 1") {
  auto env = safegym::make("SafetyCartPole-v0");
  env->reset(0);
  SECTION("cart leaves the track") {
    as_cartpole(*env).set_state({2.39, 1.0, 0.0, 0.0});
    const auto step = env->step({1.0});
    CHECK(step.terminated);
    CHECK(step.reward == 1.0);
    CHECK_FALSE(step.truncated);
  }
  SECTION("pole falls past 12 degrees") {
    as_cartpole(*env).set_state({0.0, 0.0, -0.209, -1.0});
    CHECK(env->step({1.0}).terminated);
  }
  SECTION("constant push from rest falls after 9 steps (Python reference)") {
    as_cartpole(*env).set_state({0.0, 0.0, 0.0, 0.0});
    int steps = 0;
    bool terminated = false;
    while (!terminated) {
      terminated = env->step({1.0}).terminated;
      ++steps;
    }
    CHECK(steps == 9);
  }
}

TEST_CASE("CartPole truncates at 200 steps by default") {
  auto env = safegym::make("SafetyCartPoleContinuous-v0");
  env->reset(3);
  auto& cartpole = as_cartpole(*env);
  safegym::Step step = env->step({0.0});
  for (int i = 1; i < 200; ++i) {
    REQUIRE_FALSE(step.truncated);
    cartpole.set_state({-1.0, 0.0, 0.0, 0.0});  // keep it alive: balanced, at rest
    step = env->step({0.0});
  }
  CHECK(step.truncated);
  CHECK_FALSE(step.terminated);
  CHECK(env->elapsed_steps() == 200);
}
