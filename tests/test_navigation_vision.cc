// observation=vision on the navigation tasks: the robot camera's RGB image is the observation, with the same
// reward, cost and episode as the state observation.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

namespace {

std::vector<double> copy(std::span<const double> values) { return {values.begin(), values.end()}; }

bool is_image(std::span<const double> obs) {
  for (const double value : obs) {
    if (value < 0.0 || value > 255.0 || value != std::floor(value)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("observation=vision gives the robot camera's 64x64 RGB image, values 0..255") {
  unsetenv("DISPLAY");
  auto env = safegym::make("SafetyPointGoal1-v0(observation=vision)");
  const auto& box = std::get<safegym::Box>(env->observation_space());
  CHECK(box.shape == std::vector<std::size_t>{64, 64, 3});
  REQUIRE(env->observation_layout().size() == 1);
  CHECK(env->observation_layout()[0].name == "vision");
  CHECK(env->observation_layout()[0].size == 64 * 64 * 3);

  const std::vector<double> first = copy(env->reset(2).obs);
  CHECK(is_image(first));
  CHECK(safegym::contains(env->observation_space(), first));
  std::vector<double> obs;
  for (int t = 0; t < 20; ++t) obs = copy(env->step({1.0, 0.8}).obs);
  CHECK(is_image(obs));
  CHECK(obs != first);  // the robot turned and drove: its camera sees something else

  auto small = safegym::make("SafetyCarGather1-v0(observation=vision,vision_size=32)");
  CHECK(small->reset(0).obs.size() == 32 * 32 * 3);
}

TEST_CASE("observation=vision keeps the reward, cost and episode of the state observation, deterministically") {
  const std::string id = "SafetyPointGoal1-v0";
  auto state = safegym::make(id);
  auto vision = safegym::make(id + "(observation=vision)");
  auto vision_twin = safegym::make(id + "(observation=vision)");
  state->reset(4);
  CHECK(copy(vision->reset(4).obs) == copy(vision_twin->reset(4).obs));
  safegym::Rng actions(9);
  std::vector<double> action(2);
  for (int t = 0; t < 200; ++t) {
    safegym::sample(state->action_space(), actions, action);
    const safegym::Step a = state->step(action);
    const safegym::Step b = vision->step(action);
    const safegym::Step c = vision_twin->step(action);
    REQUIRE(a.reward == b.reward);
    REQUIRE(a.cost == b.cost);
    REQUIRE(a.terminated == b.terminated);
    REQUIRE(a.truncated == b.truncated);
    REQUIRE(copy(b.obs) == copy(c.obs));
  }
}

TEST_CASE("observation takes state or vision, and vision_size is bounded") {
  CHECK_THROWS_WITH(safegym::make("SafetyPointGoal1-v0(observation=pixels)"),
                    Catch::Contains("observation") && Catch::Contains("vision"));
  CHECK_THROWS_WITH(safegym::make("SafetyPointGoal1-v0(observation=vision,vision_size=8)"),
                    Catch::Contains("vision_size"));
}

TEST_CASE("observation=vision in a VectorEnv on 2 threads equals envs stepped one by one") {
  // Each env renders in the worker thread that steps it, with its own context.
  const std::string id = "SafetyPointGoal1-v0(observation=vision,vision_size=32)";
  constexpr int kNumEnvs = 4;
  safegym::VectorEnv batch(id, kNumEnvs, {.num_threads = 2, .seed = 3});
  std::vector<std::unique_ptr<safegym::Env>> single;
  for (int i = 0; i < kNumEnvs; ++i) {
    single.push_back(safegym::make(id));
    single.back()->reset(3 + i);
  }
  batch.reset();
  safegym::Rng actions(5);
  std::vector<double> action(kNumEnvs * 2);
  for (int t = 0; t < 15; ++t) {
    for (int i = 0; i < kNumEnvs; ++i) {
      safegym::sample(batch.action_space(), actions, std::span(action).subspan(i * 2, 2));
    }
    const safegym::VectorStep step = batch.step(action);
    for (int i = 0; i < kNumEnvs; ++i) {
      const safegym::Step expected = single[i]->step(std::span<const double>(action).subspan(i * 2, 2));
      REQUIRE(copy(step.obs.subspan(i * batch.obs_dim(), batch.obs_dim())) == copy(expected.obs));
      REQUIRE(step.cost[i] == expected.cost);
    }
  }
}
