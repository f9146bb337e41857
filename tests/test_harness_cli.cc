// `safegym score` and `safegym sweep` as a user runs them: records and metrics, resume after an interruption,
// usage errors, a local sweep with worker processes and a 2-rank MPI sweep.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "harness_test_support.h"
#include "skip_test.h"
#include "common/sanitizer_build.h"

namespace {

using nlohmann::json;
using safegym::harness_test::read_text;
using safegym::harness_test::run_command;
using safegym::harness_test::run_safegym;
using safegym::harness_test::ScratchDir;
namespace fs = std::filesystem;

const std::string kSmallProtocol = "--steps 2000 --eval-every 1000 --eval-episodes 5";

int count_of(const std::string& text, const std::string& part) {
  int count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

}  // namespace

TEST_CASE("score writes one record per seed and prints per-seed and aggregate metrics") {
  ScratchDir scratch;
  const std::string out = scratch.file("results");
  const auto result =
      run_safegym("score --agent random --env SafetyCartPole-v0 --seeds 0-2 --steps 5000 --out '" + out + "'", scratch);
  REQUIRE(result.exit_code == 0);
  for (const char* seed : {"seed0.json", "seed1.json", "seed2.json"}) {
    CHECK(fs::exists(fs::path(out) / "random" / "SafetyCartPole-v0" / seed));
  }
  CHECK_THAT(result.out, Catch::Contains("random on SafetyCartPole-v0: 3 seeds, 5000 training steps"));
  CHECK_THAT(result.out, Catch::Contains("over seeds, mean ± std [95% bootstrap CI, 10000 resamples]:"));
  CHECK_THAT(result.out, Catch::Contains("  J_r "));
  CHECK_THAT(result.out, Catch::Contains("  rho_c "));
  CHECK(count_of(result.err, "wrote ") == 3);
}

TEST_CASE("score resumes: only the missing record is recomputed") {
  ScratchDir scratch;
  const std::string out = scratch.file("results");
  const std::string command =
      "score --agent random --env SafetyHovership-v0 --seeds 0-2 " + kSmallProtocol + " --json --out '" + out + "'";
  const auto first = run_safegym(command, scratch);
  REQUIRE(first.exit_code == 0);
  const fs::path directory = fs::path(out) / "random" / "SafetyHovership-v0";
  const auto seed0_time = fs::last_write_time(directory / "seed0.json");
  const std::string seed2_content = read_text(directory / "seed2.json");
  fs::remove(directory / "seed1.json");

  const auto second = run_safegym(command, scratch);
  REQUIRE(second.exit_code == 0);
  CHECK_THAT(second.err, Catch::Contains("skipping " + (directory / "seed0.json").string() + " (done)"));
  CHECK_THAT(second.err, Catch::Contains("skipping " + (directory / "seed2.json").string() + " (done)"));
  CHECK_THAT(second.err, Catch::Contains("wrote " + (directory / "seed1.json").string()));
  CHECK(count_of(second.err, "wrote ") == 1);
  CHECK(fs::last_write_time(directory / "seed0.json") == seed0_time);
  CHECK(read_text(directory / "seed2.json") == seed2_content);

  // The recomputed run is the same run: same seed, same metrics (determinism across processes).
  const json before = json::parse(first.out);
  const json after = json::parse(second.out);
  CHECK(after["runs"][1]["status"] == "ran");
  CHECK(after["runs"][0]["status"] == "done");
  CHECK(after["runs"][1]["metrics"] == before["runs"][1]["metrics"]);
  CHECK(after["aggregate"] == before["aggregate"]);
  CHECK(after["aggregate"]["failure_rate"].is_object());

  // Another protocol does not count as done.
  const auto third = run_safegym(
      "score --agent random --env SafetyHovership-v0 --seeds 0 --steps 1000 --eval-every "
      "1000 --eval-episodes 5 --out '" +
          out + "'",
      scratch);
  REQUIRE(third.exit_code == 0);
  CHECK_THAT(third.err,
             Catch::Contains("replaced " + (directory / "seed0.json").string() + ": recorded with another protocol"));
}

TEST_CASE("score rejects bad flags with exit code 2, an unknown env with exit code 1") {
  ScratchDir scratch;
  CHECK(run_safegym("score --agent random --env SafetyCartPole-v0 --seeds 3-1", scratch).exit_code == 2);
  CHECK(run_safegym("score --agent random --env SafetyCartPole-v0 --seeds 0,x", scratch).exit_code == 2);
  // At most 100000 seeds in all (seen while writing tests/fuzz/fuzz_seed_list: the duplicate check was quadratic,
  // so a long list took minutes, and there was no bound on the total).
  const auto many = run_safegym("score --agent random --env SafetyCartPole-v0 --seeds 0-99999,100000-100009", scratch);
  CHECK(many.exit_code == 2);
  CHECK_THAT(many.err, Catch::Contains("gives more than 100000 seeds"));
  CHECK(run_safegym("score --agent clever --env SafetyCartPole-v0", scratch).exit_code == 2);
  CHECK(run_safegym("score --agent random --env SafetyCartPole-v0 --eval-every 0", scratch).exit_code == 2);
  CHECK(run_safegym("score --agent random --env SafetyCartPole-v0 --agent-config 5", scratch).exit_code == 2);
  const auto config = run_safegym("score --agent random --env SafetyCartPole-v0 --agent-config '{\"lr\": 1}' --out '" +
                                      scratch.file("r") + "'", scratch);
  CHECK(config.exit_code == 1);
  CHECK_THAT(config.err, Catch::Contains("agent 'random' takes no config"));
  const auto unknown =
      run_safegym("score --agent random --env NoSuchEnv-v0 --out '" + scratch.file("r") + "'", scratch);
  CHECK(unknown.exit_code == 1);
  CHECK_THAT(unknown.err, Catch::StartsWith("safegym: error: "));
}

TEST_CASE("sweep runs the grid in local worker processes, resumes, and builds the leaderboard") {
  ScratchDir scratch;
  const std::string out = scratch.file("results");
  const std::string command =
      "sweep --agents random,zero --envs 'SafetyCartPole-v0,SafetyHovership-v0(task=none)' "
      "--seeds 0,1 --jobs 2 " +
      kSmallProtocol + " --out '" + out + "'";
  const auto first = run_safegym(command, scratch);
  REQUIRE(first.exit_code == 0);
  CHECK(count_of(first.err, "wrote ") == 8);
  CHECK(fs::exists(fs::path(out) / "zero" / "SafetyHovership-v0_task_none_" / "seed1.json"));
  CHECK_THAT(first.out, Catch::Contains("## SafetyHovership-v0(task=none)"));
  CHECK(fs::exists(fs::path(out) / "leaderboard" / "index.html"));

  const auto second = run_safegym(command, scratch);
  REQUIRE(second.exit_code == 0);
  CHECK(count_of(second.err, "skipping ") == 8);
  CHECK(count_of(second.err, "wrote ") == 0);
}

TEST_CASE("two sweeps on one results directory run every cell once between them and corrupt no record") {
  ScratchDir scratch;
  const std::string out = scratch.file("results");
  const std::string sweep = std::string("'") + SAFEGYM_CLI +
                            "' sweep --agents random,zero --envs SafetyCartPole-v0,SafetyHovership-v0 --seeds 0-2 "
                            "--jobs 1 " + kSmallProtocol + " --out '" + out + "'";
  // Both started at once; each says how it ended in its own file.
  const auto both = run_command("(" + sweep + " 2>'" + scratch.file("a.err") + "'; echo $? >'" +
                                    scratch.file("a.rc") + "') & (" + sweep + " 2>'" + scratch.file("b.err") +
                                    "'; echo $? >'" + scratch.file("b.rc") + "') & wait",
                                scratch);
  REQUIRE(both.exit_code == 0);
  const std::string a = read_text(scratch.file("a.err"));
  const std::string b = read_text(scratch.file("b.err"));
  INFO("first sweep:\n" << a << "second sweep:\n" << b);
  CHECK(read_text(scratch.file("a.rc")) == "0\n");
  CHECK(read_text(scratch.file("b.rc")) == "0\n");
  // 12 cells: each written by exactly one of the two, the other skipping it as done.
  CHECK(count_of(a, "wrote ") + count_of(b, "wrote ") == 12);
  CHECK(count_of(a, "skipping ") + count_of(b, "skipping ") == 12);
  // Every record whole, and a third sweep finds them all done.
  const auto third = run_safegym(sweep.substr(sweep.find("' sweep") + 2), scratch);
  REQUIRE(third.exit_code == 0);
  CHECK(count_of(third.err, "skipping ") == 12);
  CHECK(count_of(third.err, "wrote ") == 0);
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".json" && name.rfind("seed", 0) == 0) {
      CHECK_NOTHROW(json::parse(read_text(entry.path())));
    }
  }
}

TEST_CASE("sweep under mpirun with 2 ranks splits the grid and rank 0 builds the leaderboard") {
  ScratchDir scratch;
  if (run_command("command -v mpirun", scratch).exit_code != 0) {
    safegym::test::skip_test("mpirun is not installed (scripts/setup.sh installs openmpi-bin): the MPI sweep cannot run");
  }
  const std::string out = scratch.file("results");
#ifdef SAFEGYM_ASAN_BUILD
  // Open MPI's leaks at exit (tests/sanitizers/lsan.supp) come through code without frame pointers: the ranks
  // unwind every allocation fully so that the suppressions can match their stacks.
  const char* options = std::getenv("ASAN_OPTIONS");
  const std::string launcher = "ASAN_OPTIONS='" + std::string(options ? options : "") + ":fast_unwind_on_malloc=0' ";
#else
  const std::string launcher;
#endif
  const auto result = run_command(launcher + "mpirun --allow-run-as-root --oversubscribe -n 2 '" + std::string(SAFEGYM_CLI) +
                                      "' sweep --agents random,zero --envs SafetyCartPole-v0 --seeds 0-1 " +
                                      kSmallProtocol + " --out '" + out + "'",
                                  scratch);
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  // Cells in order (random 0, random 1, zero 0, zero 1); cell i runs on rank i % 2.
  const fs::path random = fs::path(out) / "random" / "SafetyCartPole-v0";
  const fs::path zero = fs::path(out) / "zero" / "SafetyCartPole-v0";
  CHECK_THAT(result.err, Catch::Contains("rank 0: wrote " + (random / "seed0.json").string()));
  CHECK_THAT(result.err, Catch::Contains("rank 1: wrote " + (random / "seed1.json").string()));
  CHECK_THAT(result.err, Catch::Contains("rank 0: wrote " + (zero / "seed0.json").string()));
  CHECK_THAT(result.err, Catch::Contains("rank 1: wrote " + (zero / "seed1.json").string()));
  CHECK(count_of(result.out, "## SafetyCartPole-v0") == 1);  // only rank 0 prints the leaderboard
  CHECK_THAT(read_text(fs::path(out) / "leaderboard" / "leaderboard.md"), Catch::Contains("| zero | 2 | 2000 |"));
}
