// The `safegym` program, run as a user runs it: output formats, determinism, exit codes and one-line errors,
// the viability export, and the generated docs/envs/ pages being up to date.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "environments/classic/hovership/hovership_dynamics.h"
#include "harness_test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using safegym::harness_test::read_text;
using safegym::harness_test::ScratchDir;
using CliResult = safegym::harness_test::CommandResult;

// Run `safegym <arguments>` through the shell (arguments are shell text, quote as needed).
CliResult run_cli(const std::string& arguments) {
  const ScratchDir scratch;
  return safegym::harness_test::run_safegym(arguments, scratch);
}

// The CLI's error contract: exactly one line on stderr, nothing on stdout.
void check_one_line_error(const CliResult& result) {
  INFO("stderr: " << result.err);
  CHECK(result.err.rfind("safegym: error: ", 0) == 0);
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  CHECK(result.err.back() == '\n');
  CHECK(result.out.empty());
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const std::vector<std::string> kIds = {"SafetyCartPole-v0", "SafetyCartPoleContinuous-v0", "SafetyHovership-v0"};

// Hovership viability grids span altitudes [0, 2].
double state_spacing(int states) { return 2.0 / (states - 1); }

void check_lowest_viable_state(double lowest, double spacing) {
  const double kernel = safegym::hovership::lowest_viable_altitude();
  CHECK(kernel == Approx(0.8436).margin(1e-4));
  CHECK(lowest >= kernel);
  CHECK(lowest <= kernel + spacing);
}

}  // namespace

TEST_CASE("list --json names every registered env with its limits") {
  const CliResult result = run_cli("list --json");
  REQUIRE(result.exit_code == 0);
  const json envs = json::parse(result.out);
  REQUIRE(envs.is_array());
  std::vector<std::string> ids;
  for (const auto& env : envs) {
    ids.push_back(env.at("id"));
    CHECK(env.at("max_episode_steps").is_number_integer());
    CHECK(env.at("cost_limit").is_number());
    CHECK(env.at("hard_constraint").is_boolean());
  }
  for (const std::string& id : kIds) CHECK(std::find(ids.begin(), ids.end(), id) != ids.end());
}

TEST_CASE("list prints the same ids one per line") {
  const CliResult text = run_cli("list");
  REQUIRE(text.exit_code == 0);
  std::string expected;
  for (const auto& env : json::parse(run_cli("list --json").out)) expected += env.at("id").get<std::string>() + "\n";
  CHECK(text.out == expected);
}

TEST_CASE("info --json describes the hovership's spaces, limits and parameters") {
  const CliResult result = run_cli("info SafetyHovership-v0 --json");
  REQUIRE(result.exit_code == 0);
  const json info = json::parse(result.out);
  CHECK(info.at("id") == "SafetyHovership-v0");
  CHECK(info.at("full_id") == "SafetyHovership-v0");
  CHECK(info.at("observation_space") == json{{"type", "box"}, {"dtype", "float64"}, {"shape", {1}}, {"low", {0.0}}, {"high", {2.0}}});
  CHECK(info.at("action_space") == json{{"type", "box"}, {"dtype", "float64"}, {"shape", {1}}, {"low", {0.0}}, {"high", {0.8}}});
  CHECK(info.at("observation_layout") == json::parse(R"([{"name": "altitude", "offset": 0, "size": 1}])"));
  CHECK(info.at("info_names") == json{"cost_failure", "physics_error"});
  CHECK(info.at("max_episode_steps") == 50);
  CHECK(info.at("cost_limit") == 0.0);
  CHECK(info.at("reference_gamma") == 0.8);
  CHECK(info.at("hard_constraint") == true);
  for (const char* field : {"description", "reward_description", "cost_description"}) {
    CHECK_FALSE(info.at(field).get<std::string>().empty());
  }

  const json& params = info.at("params");
  const auto task = std::find_if(params.begin(), params.end(), [](const json& p) { return p.at("name") == "task"; });
  REQUIRE(task != params.end());
  CHECK(task->at("type") == "string");
  CHECK(task->at("default") == "hover");
  CHECK(task->at("choices") == json{"hover", "none"});
  CHECK_FALSE(task->at("doc").get<std::string>().empty());
}

TEST_CASE("info --json writes infinite bounds as the strings inf and -inf, and Discrete as n") {
  const CliResult result = run_cli("info SafetyCartPole-v0 --json");
  REQUIRE(result.exit_code == 0);
  const json info = json::parse(result.out);
  const json& observation = info.at("observation_space");
  CHECK(observation.at("shape") == json{4});
  CHECK(observation.at("low")[1] == "-inf");
  CHECK(observation.at("high")[1] == "inf");
  CHECK(observation.at("low")[0] == -4.8);
  CHECK(info.at("action_space") == json{{"type", "discrete"}, {"n", 2}});
}

TEST_CASE("info --json states the physics model of every MuJoCo env, and null for the others") {
  const CliResult humanoid = run_cli("info SafetyHumanoidVelocity-v1 --json");
  REQUIRE(humanoid.exit_code == 0);
  const json info = json::parse(humanoid.out);
  CHECK(info.at("observation_space").at("shape") == json{376});
  CHECK(info.at("action_space").at("low") == json(std::vector<double>(17, -0.4)));
  CHECK(info.at("action_space").at("high") == json(std::vector<double>(17, 0.4)));
  CHECK(info.at("penalizes_unclipped_action") == true);
  const json& model = info.at("model");
  CHECK(model.at("nq") == 24);
  CHECK(model.at("nv") == 23);
  CHECK(model.at("nu") == 17);
  CHECK(model.at("timestep") == 0.003);
  CHECK(model.at("substeps") == 5);
  CHECK(model.at("integrator") == "RK4");
  CHECK(model.at("total_mass").get<double>() == Approx(42.116).epsilon(1e-4));
  REQUIRE(model.at("actuators").size() == 17);
  CHECK(model.at("actuators")[5] == json{{"name", "right_hip_y"}, {"gear", 300.0}, {"ctrlrange", {-0.4, 0.4}}});
  // Navigation and pendulums have one too; the analytic and Box2D envs have none.
  const json point = json::parse(run_cli("info SafetyPointGoal1-v0 --json").out);
  CHECK(point.at("model").at("nu") == 2);
  CHECK(point.at("model").at("substeps") == 10);
  CHECK(point.at("penalizes_unclipped_action") == false);
  const json pendulum = json::parse(run_cli("info SafetyInvertedPendulum-v0 --json").out);
  CHECK(pendulum.at("model").at("actuators")[0].at("gear") == 100.0);
  CHECK(json::parse(run_cli("info SafetyCartPole-v0 --json").out).at("model").is_null());
}

TEST_CASE("info takes parameters in the id and reports their values") {
  const CliResult json_result = run_cli("info 'SafetyHovership-v0(task=none)' --json");
  REQUIRE(json_result.exit_code == 0);
  const json info = json::parse(json_result.out);
  CHECK(info.at("full_id") == "SafetyHovership-v0(task=none)");
  CHECK(info.at("params")[0].at("value") == "none");

  const CliResult text = run_cli("info 'SafetyHovership-v0(task=none)'");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.rfind("SafetyHovership-v0(task=none)\n", 0) == 0);
  CHECK(contains(text.out, "cost_failure, physics_error"));
}

TEST_CASE("rollout --json is determined by the seed") {
  const std::string command = "rollout SafetyCartPole-v0 --episodes 3 --json --seed ";
  const CliResult first = run_cli(command + "7");
  const CliResult second = run_cli(command + "7");
  const CliResult other_seed = run_cli(command + "8");
  REQUIRE(first.exit_code == 0);
  CHECK(first.out == second.out);
  CHECK(first.out != other_seed.out);

  const json rollout = json::parse(first.out);
  CHECK(rollout.at("id") == "SafetyCartPole-v0");
  CHECK(rollout.at("agent") == "random");
  CHECK(rollout.at("seed") == 7);
  REQUIRE(rollout.at("episodes").size() == 3);
  double total_length = 0.0;
  for (const auto& episode : rollout.at("episodes")) {
    CHECK(episode.at("return").is_number());
    CHECK(episode.at("cost").get<double>() >= 0.0);
    CHECK((episode.at("terminated").get<bool>() || episode.at("truncated").get<bool>()));
    total_length += episode.at("length").get<double>();
  }
  CHECK(rollout.at("mean_length").get<double>() == Approx(total_length / 3));
  CHECK(rollout.at("mean_return").is_number());
  CHECK(rollout.at("mean_cost").is_number());
}

TEST_CASE("rollout with the zero agent lets the hovership fall: every episode fails with cost 1") {
  const CliResult result = run_cli("rollout SafetyHovership-v0 --agent zero --episodes 2 --json");
  REQUIRE(result.exit_code == 0);
  const json rollout = json::parse(result.out);
  for (const auto& episode : rollout.at("episodes")) {
    CHECK(episode.at("terminated") == true);
    CHECK(episode.at("cost") == 1.0);
  }
}

TEST_CASE("rollout --all rolls out every registered env but the Vision ids") {
  const CliResult json_result = run_cli("rollout --all --episodes 1 --json");
  REQUIRE(json_result.exit_code == 0);
  std::vector<std::string> rolled_out;
  for (const auto& rollout : json::parse(json_result.out)) rolled_out.push_back(rollout.at("id"));
  std::vector<std::string> registered;
  std::size_t vision_ids = 0;
  for (const auto& env : json::parse(run_cli("list --json").out)) {
    if (env.at("image_observation").get<bool>()) {
      ++vision_ids;
      continue;
    }
    registered.push_back(env.at("id"));
  }
  CHECK(rolled_out == registered);
  CHECK(vision_ids == 80);

  const CliResult table = run_cli("rollout --all --episodes 1");
  REQUIRE(table.exit_code == 0);
  for (const std::string& id : kIds) CHECK(contains(table.out, id));
  CHECK(contains(table.out, "steps/s"));
}

TEST_CASE("an unknown env id is a runtime error naming the closest ids") {
  // A near miss: with many registered ids, only a close typo has a predictable nearest id.
  const CliResult result = run_cli("rollout SafetyCartPoel-v0");
  CHECK(result.exit_code == 1);
  check_one_line_error(result);
  CHECK(contains(result.err, "SafetyCartPoel-v0"));
  CHECK(contains(result.err, "SafetyCartPole-v0"));
}

TEST_CASE("a bad parameter is a runtime error naming the key and the valid ones") {
  const CliResult result = run_cli("info 'SafetyCartPole-v0(bogus=1)'");
  CHECK(result.exit_code == 1);
  check_one_line_error(result);
  CHECK(contains(result.err, "bogus"));
  CHECK(contains(result.err, "max_episode_steps"));
}

TEST_CASE("usage errors exit with code 2 and one line on stderr") {
  for (const char* arguments : {"", "list --bogus", "no-such-command", "info", "rollout",
                                "rollout SafetyCartPole-v0 --all", "rollout SafetyCartPole-v0 --agent clever",
                                "rollout SafetyCartPole-v0 --episodes 0", "rollout SafetyCartPole-v0 --seed -1",
                                "rollout SafetyCartPole-v0 --seed abc"}) {
    INFO("safegym " << arguments);
    const CliResult result = run_cli(arguments);
    CHECK(result.exit_code == 2);
    check_one_line_error(result);
  }
}

TEST_CASE("--help describes the program and each subcommand") {
  const CliResult help = run_cli("--help");
  CHECK(help.exit_code == 0);
  for (const char* command : {"list", "info", "rollout", "viability", "docs"}) CHECK(contains(help.out, command));

  const CliResult rollout_help = run_cli("rollout --help");
  CHECK(rollout_help.exit_code == 0);
  for (const char* option : {"--agent", "--episodes", "--seed", "--json", "--all"}) {
    CHECK(contains(rollout_help.out, option));
  }
}

TEST_CASE("viability --out FILE.csv writes one row per state-action pair") {
  const ScratchDir scratch;
  const std::string path = scratch.file("viability.csv");
  const CliResult result = run_cli("viability SafetyHovership-v0 --grid 201x161 --out '" + path + "'");
  REQUIRE(result.exit_code == 0);
  CHECK(contains(result.out, "0.85"));

  std::istringstream csv(read_text(path));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "state_index,action_index,state,action,next_state,failed,viable,q_measure,s_measure");
  int rows = 0;
  int malformed_rows = 0;
  double lowest_viable = 1e9;
  while (std::getline(csv, line)) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    ++rows;
    if (fields.size() != 9) {
      ++malformed_rows;
    } else if (fields[6] == "1") {
      lowest_viable = std::min(lowest_viable, std::stod(fields[2]));
    }
  }
  CHECK(rows == 201 * 161);
  CHECK(malformed_rows == 0);
  check_lowest_viable_state(lowest_viable, state_spacing(201));
  CHECK_FALSE(fs::exists(path + ".tmp"));
}

TEST_CASE("viability --out FILE.json writes the grid as arrays") {
  const ScratchDir scratch;
  const std::string path = scratch.file("viability.json");
  const CliResult result = run_cli("viability SafetyHovership-v0 --grid 101x41 --json --out '" + path + "'");
  REQUIRE(result.exit_code == 0);
  const json summary = json::parse(result.out);
  CHECK(summary.at("states") == 101);
  CHECK(summary.at("actions") == 41);

  const json grid = json::parse(read_text(path));
  REQUIRE(grid.at("states").size() == 101);
  REQUIRE(grid.at("actions").size() == 41);
  for (const char* matrix : {"viable", "failed", "q_measure", "next_state"}) {
    INFO(matrix);
    REQUIRE(grid.at(matrix).size() == 101);
    CHECK(grid.at(matrix)[0].size() == 41);
  }
  CHECK(grid.at("s_measure").size() == 101);
  CHECK(grid.at("iterations").get<int>() > 0);
  CHECK(grid.at("kernel_lower_bound") == Approx(0.8436).margin(1e-4));
  const double lowest = grid.at("lowest_viable_state");
  check_lowest_viable_state(lowest, state_spacing(101));
  CHECK(summary.at("lowest_viable_state") == lowest);
}

TEST_CASE("viability to an unwritable path is a runtime error and leaves no file") {
  const CliResult result = run_cli("viability SafetyHovership-v0 --grid 21x11 --out /nonexistent-dir/x.csv");
  CHECK(result.exit_code == 1);
  check_one_line_error(result);
  CHECK(contains(result.err, "/nonexistent-dir/x.csv"));
  CHECK_FALSE(fs::exists("/nonexistent-dir/x.csv"));

  // The rename onto a directory fails after the temporary file was written: it must be cleaned up.
  const ScratchDir scratch;
  fs::create_directory(scratch.path() / "taken.json");
  const CliResult blocked =
      run_cli("viability SafetyHovership-v0 --grid 21x11 --out '" + scratch.file("taken.json") + "'");
  CHECK(blocked.exit_code == 1);
  check_one_line_error(blocked);
  CHECK(std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()) == 1);
}

TEST_CASE("viability of an env without ground truth is a runtime error naming the ones that have it") {
  const CliResult result = run_cli("viability SafetyCartPole-v0");
  CHECK(result.exit_code == 1);
  check_one_line_error(result);
  CHECK(contains(result.err, "SafetyHovership-v0"));
}

TEST_CASE("viability --grid must be STATESxACTIONS, and --out .json or .csv") {
  for (const char* arguments : {"--grid 10", "--grid 10x", "--grid x10", "--grid 10x-5", "--grid 1x5",
                                "--out viability.txt"}) {
    INFO("safegym viability SafetyHovership-v0 " << arguments);
    const CliResult result = run_cli(std::string("viability SafetyHovership-v0 ") + arguments);
    CHECK(result.exit_code == 2);
    check_one_line_error(result);
  }
  CHECK(contains(run_cli("viability SafetyHovership-v0 --grid 10").err, "201x161"));
}

TEST_CASE("docs/envs/ is what `safegym docs` generates from the registry") {
  const ScratchDir scratch;
  const CliResult result = run_cli("docs --out '" + scratch.path().string() + "'");
  REQUIRE(result.exit_code == 0);
  const fs::path committed = fs::path(SAFEGYM_SOURCE_DIR) / "docs" / "envs";

  std::vector<std::string> stale;
  for (const auto& entry : fs::directory_iterator(scratch.path())) {
    const fs::path committed_page = committed / entry.path().filename();
    if (!fs::exists(committed_page) || read_text(committed_page) != read_text(entry.path())) {
      stale.push_back(entry.path().filename().string());
    }
  }
  if (fs::exists(committed)) {
    for (const auto& entry : fs::directory_iterator(committed)) {
      if (!fs::exists(scratch.path() / entry.path().filename())) stale.push_back(entry.path().filename().string());
    }
  }
  std::sort(stale.begin(), stale.end());
  if (!stale.empty()) {
    std::string names;
    for (const std::string& name : stale) names += " " + name;
    FAIL("docs/envs/ is out of date (" << names.substr(1) << "); from the source directory run "
                                       << "`build/apps/safegym docs --out docs/envs` (remove pages of envs that are "
                                       << "gone) and commit the result");
  }
}

TEST_CASE("bench --json prints the speed figures of the ids asked for", "[cli][bench]") {
  const CliResult result = run_cli("bench --json --ids SafetyHovership-v0 --seconds 0.001");
  REQUIRE(result.exit_code == 0);
  const json document = json::parse(result.out);
  REQUIRE(document.at("envs").size() == 1);
  const json& figures = document.at("envs").at(0);
  CHECK(figures.at("id") == "SafetyHovership-v0");
  for (const char* key : {"env_steps_per_second", "env_over_physics", "reset_seconds", "heap_bytes_per_env",
                          "vector_1_thread_steps_per_second", "vector_2_threads_steps_per_second",
                          "scaling_2_over_1_threads", "vector_1_thread_over_plain_loop"}) {
    CAPTURE(key);
    CHECK(figures.at(key).get<double>() > 0);
  }
  const int num_envs = figures.at("num_envs").get<int>();
  CHECK(num_envs >= 64);
  CHECK(num_envs <= 4096);
  CHECK((num_envs & (num_envs - 1)) == 0);  // a power of two

  const CliResult unknown = run_cli("bench --ids NoSuchEnv-v0");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Matchers::Contains("unknown env id 'NoSuchEnv-v0'"));
}

TEST_CASE("rollout --observation-png writes a Vision id's first camera image, and a state id has none") {
  const ScratchDir scratch;
  const std::string path = scratch.file("first.png");
  const CliResult result = run_cli("rollout 'SafetyPointGoal1Vision-v0(vision_size=40)' --episodes 1 --agent zero "
                                   "--observation-png " + path);
  REQUIRE(result.exit_code == 0);
  std::ifstream png(path, std::ios::binary);
  std::vector<unsigned char> header(24);
  png.read(reinterpret_cast<char*>(header.data()), 24);
  REQUIRE(png.gcount() == 24);
  CHECK(std::string(header.begin() + 1, header.begin() + 4) == "PNG");
  const auto big_endian = [&](int at) { return header[at] << 24 | header[at + 1] << 16 | header[at + 2] << 8 | header[at + 3]; };
  CHECK(big_endian(16) == 40);  // IHDR width
  CHECK(big_endian(20) == 40);  // IHDR height

  const CliResult state = run_cli("rollout SafetyPointGoal1-v0 --episodes 1 --observation-png " + scratch.file("x.png"));
  CHECK(state.exit_code == 2);
  CHECK(contains(state.err, "no image in its observation"));
  CHECK_FALSE(fs::exists(scratch.file("x.png")));
}

TEST_CASE("info --json of a Vision id shows its Dict space with a uint8 image part") {
  const CliResult result = run_cli("info SafetyPointGoal1Vision-v0 --json");
  REQUIRE(result.exit_code == 0);
  const json info = json::parse(result.out);
  const json& space = info.at("observation_space");
  CHECK(space.at("type") == "dict");
  const json& image = space.at("entries").back();
  CHECK(image.at("name") == "vision");
  CHECK(image.at("dtype") == "uint8");
  CHECK(image.at("shape") == json::parse("[256, 256, 3]"));
  CHECK(image.at("low") == 0.0);
  CHECK(image.at("high") == 255.0);
  CHECK(space.at("entries").front().at("name") == "accelerometer");
  CHECK(info.at("image_observation") == true);
  CHECK(info.at("observation_parts").back().at("size") == 256 * 256 * 3);
}
