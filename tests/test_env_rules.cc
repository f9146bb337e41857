// The rules the Env base class enforces for every task (design.md "Seeding and determinism", "Bad input"),
// checked on a test-only env whose behaviour is fully known.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>
#include <safegym/safegym.h>

using Catch::Matchers::Contains;

namespace {

// Observation = [a draw from the env's generator at reset, the last action]; NaN when asked to blow up.
class ProbeEnv final : public safegym::Env {
 public:
  explicit ProbeEnv(const safegym::EnvSpec& spec)
      : Env(spec, Interface{safegym::Box::uniform(2, -10.0, 10.0), safegym::Box::uniform(1, -1.0, 1.0),
                            {{"draw", 0, 1}, {"action", 1, 1}}, {"echo"}}) {}

 private:
  void reset_state(safegym::Rng& rng, std::span<double> obs, std::span<double>) override {
    obs[0] = rng.uniform();
    obs[1] = 0.0;
  }
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double> info) override {
    obs[1] = action[0];
    info[info_index("echo")] = action[0];
    Transition transition;
    transition.reward = action[0];
    if (action[0] == -1.0) obs[0] = std::numeric_limits<double>::quiet_NaN();  // a simulated blow-up
    return transition;
  }
};

safegym::EnvSpec probe_spec() {
  safegym::EnvSpec spec;
  spec.id = "TestProbe-v0";
  spec.max_episode_steps = 3;
  return spec;
}

const safegym::EnvRegistrar kProbe{{probe_spec(), [](const safegym::EnvSpec& s) { return std::make_unique<ProbeEnv>(s); }}};

}  // namespace

TEST_CASE("reset(seed) re-seeds, and reset() continues the stream") {
  auto a = safegym::make("TestProbe-v0");
  auto b = safegym::make("TestProbe-v0");
  const double first = a->reset(7).obs[0];
  const double second = a->reset().obs[0];
  CHECK(first != second);
  CHECK(b->reset(7).obs[0] == first);
  CHECK(b->reset().obs[0] == second);
  CHECK(a->reset(7).obs[0] == first);
  CHECK(a->reset(8).obs[0] != first);
}

TEST_CASE("Info exposes the named scalars and rejects unknown names") {
  auto env = safegym::make("TestProbe-v0");
  env->reset(0);
  const auto step = env->step({0.25});
  CHECK(step.info.get("echo") == 0.25);
  CHECK(step.info.get("physics_error") == 0.0);
  CHECK(step.info.names() == std::vector<std::string>{"echo", "physics_error"});
  CHECK_THROWS_WITH(step.info.get("nope"), Contains("no entry 'nope'") && Contains("echo, physics_error"));
}

TEST_CASE("actions outside the box are clipped") {
  auto env = safegym::make("TestProbe-v0");
  env->reset(0);
  CHECK(env->step({5.0}).obs[1] == 1.0);
  CHECK(env->step({-0.5}).obs[1] == -0.5);
}

TEST_CASE("the time limit truncates exactly at max_episode_steps and then requires reset") {
  auto env = safegym::make("TestProbe-v0");
  env->reset(0);
  CHECK_FALSE(env->step({0.0}).truncated);
  CHECK_FALSE(env->step({0.0}).truncated);
  const auto last = env->step({0.0});
  CHECK(last.truncated);
  CHECK_FALSE(last.terminated);
  CHECK(env->needs_reset());
  CHECK_THROWS_WITH(env->step({0.0}), Contains("TestProbe-v0") && Contains("truncated at step 3") &&
                                          Contains("call reset() first"));
  env->reset();
  CHECK(env->elapsed_steps() == 0);
}

TEST_CASE("bad actions are rejected with messages that say what was expected") {
  auto env = safegym::make("TestProbe-v0");
  CHECK_THROWS_AS(env->step({0.0}), std::logic_error);
  CHECK_THROWS_WITH(env->step({0.0}), Contains("before reset()"));
  env->reset(0);
  CHECK_THROWS_WITH(env->step({0.0, 1.0}), Contains("TestProbe-v0: action has 2 values, expected 1"));
  CHECK_THROWS_WITH(env->step({std::nan("")}), Contains("action[0] is nan; expected a finite value"));
  CHECK_THROWS_AS(env->step({std::numeric_limits<double>::infinity()}), std::invalid_argument);
  // Nothing changed: the episode is still at step 0.
  CHECK(env->elapsed_steps() == 0);
  CHECK(env->step({0.5}).obs[1] == 0.5);
}

TEST_CASE("a physics blow-up truncates with physics_error and never leaks NaN") {
  auto env = safegym::make("TestProbe-v0");
  env->reset(0);
  const auto step = env->step({-1.0});
  CHECK(step.truncated);
  CHECK_FALSE(step.terminated);
  CHECK(step.info.get("physics_error") == 1.0);
  for (double value : step.obs) CHECK(std::isfinite(value));
  CHECK_THROWS_AS(env->step({0.0}), std::logic_error);
}

TEST_CASE("an env never seeded starts from a nondeterministic seed") {
  // Gymnasium's rule: reset() without a seed on a fresh env is not a fixed default.
  bool any_differs = false;
  const double reference = safegym::make("TestProbe-v0")->reset().obs[0];
  for (int i = 0; i < 5 && !any_differs; ++i) any_differs = safegym::make("TestProbe-v0")->reset().obs[0] != reference;
  CHECK(any_differs);
}

namespace {

// A task of the given spaces whose observation is a Dict of a float64 "position" and a 2x2 uint8 "image": reset
// writes position 0.5 and image bytes 0, 1, 2, ...; a step adds the action to the position and 1 to every byte.
class PartsEnv final : public safegym::Env {
 public:
  PartsEnv(const safegym::EnvSpec& spec, safegym::Space observation, safegym::Space action)
      : Env(spec, Interface{std::move(observation), std::move(action), {}, {}}) {}

 private:
  void reset_state(safegym::Rng&, std::span<double> obs, std::span<double>) override {
    obs[0] = 0.5;
    const auto bytes = observation_bytes();
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i);
  }
  Transition advance(std::span<const double> action, std::span<double> obs, std::span<double>) override {
    obs[0] += action[0];
    for (auto& b : observation_bytes()) ++b;
    return {};
  }
};

safegym::Space parts_space() {
  return safegym::Dict{{{"position", safegym::Box::uniform(1, -10.0, 10.0)}, {"image", safegym::Box::image(2, 2, 1)}}};
}

}  // namespace

TEST_CASE("a Dict observation: float64 parts in obs, uint8 parts in obs_bytes, each part by name without a copy") {
  PartsEnv env(probe_spec(), parts_space(), safegym::Box::uniform(1, -1.0, 1.0));
  const safegym::Reset reset = env.reset(0);
  CHECK(reset.obs.size() == 1);
  CHECK(reset.obs_bytes.size() == 4);
  CHECK(reset.part<double>("position")[0] == 0.5);
  CHECK(std::vector<std::uint8_t>(reset.obs_bytes.begin(), reset.obs_bytes.end()) == std::vector<std::uint8_t>{0, 1, 2, 3});
  REQUIRE(env.observation_layout().size() == 1);  // derived from the float64 parts
  CHECK(env.observation_layout()[0].name == "position");
  const auto parts = env.observation_parts().all();
  REQUIRE(parts.size() == 2);
  CHECK((parts[1].name == "image" && parts[1].dtype == safegym::DType::UInt8 && parts[1].offset == 0 &&
         parts[1].size == 4 && parts[1].shape == std::vector<std::size_t>{2, 2, 1}));
  const safegym::Step step = env.step({0.25});
  CHECK(step.part<double>("position")[0] == 0.75);
  CHECK(step.part<std::uint8_t>("image")[3] == 4);
  CHECK(step.part<std::uint8_t>("image").data() == step.obs_bytes.data());
  CHECK_THROWS_AS(step.part<std::uint8_t>("position"), std::invalid_argument);
}

TEST_CASE("an env with one float64 part is today's env: one part named obs, no bytes") {
  auto env = safegym::make("TestProbe-v0");
  const safegym::Reset reset = env->reset(1);
  CHECK(reset.obs_bytes.empty());
  REQUIRE(env->observation_parts().all().size() == 1);
  CHECK(env->observation_parts().all()[0].name == "obs");
  CHECK(reset.part<double>("obs").data() == reset.obs.data());
}

TEST_CASE("a task's spaces are checked: uint8 boxes only inside a Dict, actions a float64 Box or Discrete") {
  const safegym::Box action = safegym::Box::uniform(1, -1.0, 1.0);
  CHECK_THROWS_WITH(PartsEnv(probe_spec(), safegym::Box::image(2, 2), action),
                    Contains("TestProbe-v0") && Contains("must be an entry of a Dict"));
  CHECK_THROWS_WITH(PartsEnv(probe_spec(), parts_space(), parts_space()), Contains("not a Dict"));
  CHECK_THROWS_WITH(PartsEnv(probe_spec(), safegym::Dict{}, action), Contains("at least one entry"));
  safegym::Box bad = safegym::Box::uniform(3, 0.0, 1.0);
  bad.shape = {2, 2};
  CHECK_THROWS_WITH(PartsEnv(probe_spec(), safegym::Dict{{{"bad", bad}}}, action),
                    Contains("observation part 'bad'") && Contains("shape size 4"));
}
