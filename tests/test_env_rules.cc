// The rules the Env base class enforces for every task (design.md "Seeding and determinism", "Bad input"),
// checked on a test-only env whose behaviour is fully known.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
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
