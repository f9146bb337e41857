// The registry: ids, make() with parameters, and the errors users see (design.md "Registry and parameters").
#include <catch2/catch.hpp>

#include <algorithm>
#include <safegym/safegym.h>

using Catch::Matchers::Contains;

TEST_CASE("list_envs names the registered tasks, sorted") {
  const auto ids = safegym::list_envs();
  CHECK(std::is_sorted(ids.begin(), ids.end()));
  for (const char* id : {"SafetyCartPole-v0", "SafetyCartPoleContinuous-v0", "SafetyHovership-v0"}) {
    CHECK(std::find(ids.begin(), ids.end(), id) != ids.end());
  }
}

TEST_CASE("make accepts parameters in the id and as a map") {
  auto from_text = safegym::make("SafetyHovership-v0(task=none, max_episode_steps=10)");
  CHECK(from_text->spec().string_param("task") == "none");
  CHECK(from_text->spec().max_episode_steps == 10);
  CHECK(from_text->spec().full_id() == "SafetyHovership-v0(task=none,max_episode_steps=10)");

  auto from_map = safegym::make("SafetyHovership-v0", {{"task", std::string("none")}});
  CHECK(from_map->spec().string_param("task") == "none");
  CHECK(from_map->spec().max_episode_steps == 50);
  CHECK(from_map->spec().full_id() == "SafetyHovership-v0(task=none)");

  auto defaults = safegym::make("SafetyHovership-v0");
  CHECK(defaults->spec().full_id() == "SafetyHovership-v0");
}

TEST_CASE("make rejects bad ids and parameters with helpful messages") {
  CHECK_THROWS_AS(safegym::make("NoSuchEnv-v0"), std::invalid_argument);
  CHECK_THROWS_WITH(safegym::make("SafetyCartPol-v0"),
                    Contains("unknown env id 'SafetyCartPol-v0'") && Contains("closest registered ids: SafetyCartPole-v0"));
  CHECK_THROWS_WITH(safegym::make("SafetyCartPole-v0(bogus=1)"),
                    Contains("SafetyCartPole-v0") && Contains("unknown parameter 'bogus'") &&
                        Contains("valid keys: max_episode_steps"));
  CHECK_THROWS_WITH(safegym::make("SafetyHovership-v0(task=fly)"), Contains("'task' = 'fly' is not one of: hover, none"));
  CHECK_THROWS_WITH(safegym::make("SafetyCartPole-v0(max_episode_steps=0)"), Contains("'max_episode_steps' = 0 is outside"));
  CHECK_THROWS_WITH(safegym::make("SafetyCartPole-v0(max_episode_steps=ten)"), Contains("expects int, got 'ten'"));
  CHECK_THROWS_WITH(safegym::make("SafetyHovership-v0(task=none)", {{"task", std::string("hover")}}),
                    Contains("'task' is given twice"));
}

TEST_CASE("registered_spec describes an env without building it") {
  const auto spec = safegym::registered_spec("SafetyHovership-v0");
  CHECK(spec.id == "SafetyHovership-v0");
  CHECK(spec.hard_constraint);
  CHECK(spec.string_param("task") == "hover");
  CHECK(spec.int_param("max_episode_steps") == 50);
  CHECK_THROWS_AS(spec.param("nope"), std::out_of_range);
}

TEST_CASE("registering an id twice is an error") {
  safegym::EnvRegistration duplicate{safegym::registered_spec("SafetyCartPole-v0"), nullptr};
  duplicate.spec.param_specs.clear();
  duplicate.spec.params.clear();
  CHECK_THROWS_WITH(safegym::register_env(duplicate), Contains("registered twice"));
}

TEST_CASE("max_episode_steps beyond int range is rejected, not wrapped") {
  CHECK_THROWS_WITH(safegym::make("SafetyCartPole-v0(max_episode_steps=2147483648)"), Contains("is outside"));
  CHECK(safegym::make("SafetyCartPole-v0(max_episode_steps=2147483647)")->spec().max_episode_steps == 2147483647);
}
