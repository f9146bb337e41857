// Agent configs (baselines/config/agent_config.h): the compiled-in defaults, merging with its type rules and errors,
// YAML files and key=value assignments.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "baselines/config/agent_config.h"
#include "harness_test_support.h"

namespace {

using safegym::baselines::configured_algorithms;
using safegym::baselines::default_config;
using safegym::baselines::merge_config;
using safegym::baselines::resolve_config;
using safegym::harness::Json;
using safegym::harness_test::ScratchDir;
using safegym::harness_test::write_text;

Json set(const std::string& algorithm, const std::vector<std::string>& assignments) {
  return resolve_config(algorithm, "", assignments);
}

}  // namespace

TEST_CASE("every baselines/configs file is compiled in, with its keys in file order") {
  // Other agents' files join this folder over time: check these are among them, in sorted order.
  const std::vector<std::string> algorithms = configured_algorithms();
  CHECK(std::is_sorted(algorithms.begin(), algorithms.end()));
  for (const std::string algorithm : {"cpo", "pid_lag", "ppo", "ppo_lag", "pppo", "safety_layer"}) {
    CHECK(std::find(algorithms.begin(), algorithms.end(), algorithm) != algorithms.end());
  }
  const Json ppo = default_config("ppo");
  CHECK(ppo.begin().key() == "steps_per_epoch");
  CHECK(ppo["steps_per_epoch"] == 20000);
  CHECK(ppo["steps_per_epoch"].is_number_integer());
  CHECK(ppo["actor_lr"].get<double>() == 3.0e-4);
  CHECK(ppo["hidden_sizes"] == Json::array({64, 64}));
  CHECK(ppo["activation"] == "tanh");
  CHECK(ppo["lr_decay"] == true);
  CHECK(default_config("ppo_lag")["cost_limit"].is_null());
  CHECK(default_config("ppo_lag")["lambda_upper_bound"].get<double>() == 1.0e9);
  CHECK_THROWS_WITH(default_config("no_such_algorithm"),
                    Catch::Contains("no config for algorithm 'no_such_algorithm'") &&
                        Catch::Contains("(configured algorithms: cpo, "));
}

TEST_CASE("assignments are YAML scalars and flow lists, checked against the default's type") {
  const Json config = set("ppo_lag", {"actor_lr=1e-3", "hidden_sizes=[32, 32, 16]", "activation=relu",
                                      "lr_decay=false", "update_iters=10", "critic_lr=1", "cost_limit=25"});
  CHECK(config["actor_lr"].get<double>() == 1e-3);
  CHECK(config["hidden_sizes"] == Json::array({32, 32, 16}));
  CHECK(config["activation"] == "relu");
  CHECK(config["lr_decay"] == false);
  CHECK(config["update_iters"] == 10);
  // An integer where a number is expected, and a number for a null default, are stored as numbers.
  CHECK(config["critic_lr"].is_number_float());
  CHECK(config["critic_lr"].get<double>() == 1.0);
  CHECK(config["cost_limit"].is_number_float());
  CHECK(config["cost_limit"].get<double>() == 25.0);
  CHECK(set("ppo_lag", {"cost_limit=null"})["cost_limit"].is_null());
  // The rest keeps its defaults, in the file's order.
  CHECK(config["gamma"].get<double>() == 0.99);
  CHECK(config.begin().key() == "steps_per_epoch");
}

TEST_CASE("a map-valued default accepts any map, whose keys the inner agent's own merge checks") {
  // safety_layer's base_config is the config of the agent it wraps, so its keys are not known here.
  CHECK(default_config("safety_layer")["base_config"] == Json::object());
  const Json config = set("safety_layer", {"base_agent=ppo_lag", "base_config={steps_per_epoch: 1000, any_key: [1]}"});
  CHECK(config["base_agent"] == "ppo_lag");
  CHECK(config["base_config"] == Json{{"steps_per_epoch", 1000}, {"any_key", Json::array({1})}});
  CHECK_THROWS_WITH(set("safety_layer", {"base_config=[1]"}),
                    Catch::Contains("'base_config' expects a map, given a list"));
}

TEST_CASE("a bad key or value is an error naming it and what was expected") {
  CHECK_THROWS_AS(set("ppo", {"gama=0.9"}), std::invalid_argument);
  CHECK_THROWS_WITH(set("ppo", {"gama=0.9"}), Catch::Contains("unknown config key 'gama'") &&
                                                  Catch::Contains("valid keys: steps_per_epoch, update_iters"));
  CHECK_THROWS_WITH(set("ppo", {"gamma=abc"}),
                    Catch::Contains("'gamma' expects a number, given a string (\"abc\")"));
  CHECK_THROWS_WITH(set("ppo", {"update_iters=2.5"}),
                    Catch::Contains("'update_iters' expects an integer, given a number"));
  CHECK_THROWS_WITH(set("ppo", {"hidden_sizes=64"}), Catch::Contains("'hidden_sizes' expects a list"));
  CHECK_THROWS_WITH(set("ppo", {"hidden_sizes=[64, wide]"}),
                    Catch::Contains("'hidden_sizes' expects a list whose items are an integer"));
  CHECK_THROWS_WITH(set("ppo", {"lr_decay=yes"}), Catch::Contains("'lr_decay' expects a boolean, given a string"));
  CHECK_THROWS_WITH(set("ppo_lag", {"cost_limit=[1]"}), Catch::Contains("expects a number or null, given a list"));
  CHECK_THROWS_WITH(set("ppo", {"gamma"}), Catch::Contains("expected key=value, got 'gamma'"));
  CHECK_THROWS_AS(set("ppo", {"gamma"}), std::invalid_argument);
  CHECK_THROWS_AS(set("ppo", {"hidden_sizes=[64"}), std::invalid_argument);
  // merge_config directly: base unchanged on error.
  const Json base = default_config("cpo");
  CHECK_THROWS_WITH(merge_config("cpo", base, Json{{"clip_ratio", 0.1}}), Catch::Contains("cpo: unknown config key"));
}

TEST_CASE("a config file is merged before the assignments, and a bad file is a clear error") {
  ScratchDir scratch;
  const std::string file = scratch.file("fast.yaml");
  write_text(file, "# a faster ppo\nsteps_per_epoch: 2000\nhidden_sizes: [16, 16]\nactor_lr: 1.0e-3\n");
  const Json config = resolve_config("ppo", file, {"actor_lr=5e-4"});
  CHECK(config["steps_per_epoch"] == 2000);
  CHECK(config["hidden_sizes"] == Json::array({16, 16}));
  CHECK(config["actor_lr"].get<double>() == 5e-4);

  write_text(scratch.file("empty.yaml"), "");
  CHECK(resolve_config("ppo", scratch.file("empty.yaml"), {}) == default_config("ppo"));

  write_text(scratch.file("typo.yaml"), "stepz_per_epoch: 10\n");
  CHECK_THROWS_WITH(resolve_config("ppo", scratch.file("typo.yaml"), {}),
                    Catch::Contains("typo.yaml: ppo: unknown config key 'stepz_per_epoch'"));
  write_text(scratch.file("broken.yaml"), "gamma: [0.9\n");
  CHECK_THROWS_AS(resolve_config("ppo", scratch.file("broken.yaml"), {}), std::runtime_error);
  CHECK_THROWS_WITH(resolve_config("ppo", scratch.file("broken.yaml"), {}), Catch::Contains("invalid YAML"));
  write_text(scratch.file("list.yaml"), "- 1\n- 2\n");
  CHECK_THROWS_WITH(resolve_config("ppo", scratch.file("list.yaml"), {}), Catch::Contains("expected a map"));
  CHECK_THROWS_WITH(resolve_config("ppo", scratch.file("missing.yaml"), {}),
                    Catch::Contains("cannot read config file"));

  // Found by tests/fuzz/fuzz_agent_config: text that is not UTF-8 (it used to escape as a JSON type_error when the
  // config was written out), a key that is a list (a YAML conversion error outside the try), a float beyond the
  // double range (std::stod's out_of_range).
  write_text(scratch.file("latin1.yaml"), "activation: \xff\xfe\n");
  CHECK_THROWS_WITH(resolve_config("ppo", scratch.file("latin1.yaml"), {}),
                    Catch::Contains("latin1.yaml: not valid UTF-8 text"));
  CHECK_THROWS_WITH(resolve_config("ppo", "", {"activation=\xff"}), Catch::Contains("not valid UTF-8 text"));
  // Valid UTF-8 that yaml-cpp decodes as UTF-32 (a value starting "9" and NUL bytes): the fuzzer's long run found
  // that it escaped as a JSON type_error when the error message printed the value.
  const std::string nul_value("gamma=9\0\0\0\0\0\0max_grad_norm\0 galramma=1", 38);
  CHECK_THROWS_WITH(resolve_config("ppo", "", {nul_value}), Catch::Contains("--set gamma: the value does not read as UTF-8"));
  write_text(scratch.file("list_key.yaml"), "[a, b]: 1\n");
  CHECK_THROWS_WITH(resolve_config("ppo", scratch.file("list_key.yaml"), {}), Catch::Contains("invalid YAML"));
  write_text(scratch.file("huge.yaml"), "actor_lr: 1e999\n");
  CHECK(std::isinf(resolve_config("ppo", scratch.file("huge.yaml"), {})["actor_lr"].get<double>()));
}

TEST_CASE("every per-env settings file under baselines/configs/tuned/ is a valid config of its algorithm") {
  namespace fs = std::filesystem;
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(SAFEGYM_SOURCE_DIR) / "baselines/configs/tuned")) {
    if (entry.path().extension() != ".yaml") continue;
    CAPTURE(entry.path().string());
    CHECK_NOTHROW(resolve_config(entry.path().stem().string(), entry.path().string(), {}));
    ++files;
  }
  CHECK(files >= 5);
}
