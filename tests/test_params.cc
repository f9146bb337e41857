// Parameter parsing and validation (design.md "Registry and parameters").
#include <catch2/catch.hpp>

#include <safegym/safegym.h>

using Catch::Matchers::Contains;
using safegym::ParamSpec;
using safegym::ParamType;
using safegym::Params;

namespace {

std::vector<ParamSpec> example_specs() {
  return {{"hazards_num", ParamType::Int, std::int64_t{8}, "number of hazards", 0.0, 50.0, {}},
          {"size", ParamType::Double, 0.2, "radius", 0.0, std::nullopt, {}},
          {"constrain_indicator", ParamType::Bool, true, "0/1 cost", std::nullopt, std::nullopt, {}},
          {"task", ParamType::String, std::string("hover"), "task", std::nullopt, std::nullopt, {"hover", "none"}}};
}

}  // namespace

TEST_CASE("parse_id splits the id from its parameters") {
  const auto plain = safegym::parse_id("SafetyPointGoal1-v0");
  CHECK(plain.id == "SafetyPointGoal1-v0");
  CHECK(plain.raw_params.empty());

  const auto with = safegym::parse_id("SafetyPointGoal1-v0(hazards_num=4, constrain_indicator=false)");
  CHECK(with.id == "SafetyPointGoal1-v0");
  CHECK(with.raw_params.at("hazards_num") == "4");
  CHECK(with.raw_params.at("constrain_indicator") == "false");

  CHECK(safegym::parse_id("X-v0()").raw_params.empty());
}

TEST_CASE("parse_id rejects malformed text") {
  CHECK_THROWS_WITH(safegym::parse_id("X-v0(a=1"), Contains("must end with ')'"));
  CHECK_THROWS_WITH(safegym::parse_id("X-v0(a)"), Contains("key=value"));
  CHECK_THROWS_WITH(safegym::parse_id("X-v0(a=1,a=2)"), Contains("given twice"));
  CHECK_THROWS_WITH(safegym::parse_id("X-v0(=2)"), Contains("no key"));
  CHECK_THROWS_WITH(safegym::parse_id("X-v0)"), Contains("unbalanced"));
  // A control byte is refused first, shown escaped: a NUL used to cut every message that quoted the id short
  // (tests/fuzz/fuzz_env_id).
  CHECK_THROWS_WITH(safegym::parse_id(std::string("\0\0npp-v1(a=1)", 13)),
                    Contains("env id '\\x00\\x00npp-v1(a=1)' contains the control character \\x00 at offset 0"));
  CHECK_THROWS_WITH(safegym::parse_id("SafetyCartPole-v0(max_episode_steps=1\n)"),
                    Contains("control character \\x0a at offset 37"));
}

TEST_CASE("parse_value converts text to the declared type") {
  const auto specs = example_specs();
  CHECK(std::get<std::int64_t>(safegym::parse_value(specs[0], "12", "X")) == 12);
  CHECK(std::get<double>(safegym::parse_value(specs[1], "0.5", "X")) == 0.5);
  CHECK(std::get<bool>(safegym::parse_value(specs[2], "false", "X")) == false);
  CHECK(std::get<std::string>(safegym::parse_value(specs[3], "none", "X")) == "none");
  CHECK_THROWS_WITH(safegym::parse_value(specs[0], "1.5", "X"), Contains("'hazards_num' expects int, got '1.5'"));
  CHECK_THROWS_WITH(safegym::parse_value(specs[1], "abc", "X"), Contains("expects double"));
  CHECK_THROWS_WITH(safegym::parse_value(specs[2], "yes", "X"), Contains("expects bool"));
}

TEST_CASE("resolve_params fills defaults and checks every given value") {
  const auto specs = example_specs();
  const Params resolved = safegym::resolve_params(specs, {{"hazards_num", std::int64_t{3}}}, "X-v0");
  CHECK(std::get<std::int64_t>(resolved.at("hazards_num")) == 3);
  CHECK(std::get<double>(resolved.at("size")) == 0.2);
  CHECK(std::get<std::string>(resolved.at("task")) == "hover");

  // An int where a double is declared is promoted.
  CHECK(std::get<double>(safegym::resolve_params(specs, {{"size", std::int64_t{1}}}, "X-v0").at("size")) == 1.0);

  CHECK_THROWS_WITH(safegym::resolve_params(specs, {{"bogus", 1.0}}, "X-v0"),
                    Contains("X-v0") && Contains("unknown parameter 'bogus'") &&
                        Contains("hazards_num, size, constrain_indicator, task"));
  CHECK_THROWS_WITH(safegym::resolve_params(specs, {{"hazards_num", 2.5}}, "X-v0"),
                    Contains("'hazards_num' expects int, got double"));
  CHECK_THROWS_WITH(safegym::resolve_params(specs, {{"hazards_num", std::int64_t{51}}}, "X-v0"),
                    Contains("outside [0.0, 50.0]"));
  CHECK_THROWS_WITH(safegym::resolve_params(specs, {{"size", -1.0}}, "X-v0"), Contains("'size' = -1.0 is outside"));
  CHECK_THROWS_WITH(safegym::resolve_params(specs, {{"task", std::string("fly")}}, "X-v0"),
                    Contains("'task' = 'fly' is not one of: hover, none"));
}

TEST_CASE("to_string writes values back as id text") {
  CHECK(safegym::to_string(safegym::ParamValue(true)) == "true");
  CHECK(safegym::to_string(safegym::ParamValue(std::int64_t{4})) == "4");
  CHECK(safegym::to_string(safegym::ParamValue(2.0)) == "2.0");
  CHECK(safegym::to_string(safegym::ParamValue(0.25)) == "0.25");
  CHECK(safegym::to_string(safegym::ParamValue(std::string("none"))) == "none");
}
