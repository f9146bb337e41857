// Checkpoints written by earlier builds stay readable, and mean the same: every committed checkpoint (the fixtures
// of every built-in agent in tests/golden/checkpoints/, made by scripts/make_checkpoint_fixtures.sh; the reference
// policies in leaderboard/policies/; the resumable 1e7 runs under leaderboard/results/) is read and written back,
// and the bytes must be the ones on disk. Any change to an agent's serializer that reorders, drops or adds a field
// fails here, naming the file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "baselines/register_baselines.h"
#include "harness/checkpoint.h"
#include "harness_test_support.h"

namespace {

namespace fs = std::filesystem;
using safegym::harness_test::read_text;
using safegym::harness_test::ScratchDir;

const fs::path kRepository = SAFEGYM_SOURCE_DIR;

std::vector<fs::path> checkpoints_under(const fs::path& folder) {
  std::vector<fs::path> found;
  if (!fs::is_directory(folder)) return found;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".sgckpt") found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Read `path` and write it back into `scratch`; the two files' bytes.
std::pair<std::string, std::string> round_trip(const fs::path& path, const ScratchDir& scratch) {
  const safegym::harness::LoadedCheckpoint loaded = safegym::harness::read_checkpoint(path.string());
  const std::string copy = scratch.file("copy.sgckpt");
  safegym::harness::write_checkpoint(copy, loaded.checkpoint, *loaded.agent);
  return {read_text(path.string()), read_text(copy)};
}

// TL-SS checkpoints name their supervisor relative to the repository.
struct InRepository {
  fs::path before = fs::current_path();
  InRepository() {
    safegym::baselines::register_baseline_agents();
    fs::current_path(kRepository);
  }
  ~InRepository() { fs::current_path(before); }
};

}  // namespace

TEST_CASE("every built-in agent's committed fixture reads and writes back to the same bytes") {
  const InRepository here;
  const auto fixtures = checkpoints_under(kRepository / "tests" / "golden" / "checkpoints");
  // One per agent: random, zero, the five on-policy agents, the seven off-policy ones and the safety layer.
  REQUIRE(fixtures.size() == 15);
  for (const fs::path& path : fixtures) {
    INFO(path.string());
    const ScratchDir scratch;
    const auto [original, rewritten] = round_trip(path, scratch);
    CHECK(original.size() == rewritten.size());
    CHECK((original == rewritten));
  }
}

TEST_CASE("the committed reference policies and long-run checkpoints read and write back to the same bytes") {
  const InRepository here;
  std::vector<fs::path> committed = checkpoints_under(kRepository / "leaderboard" / "policies");
  for (const fs::path& path : checkpoints_under(kRepository / "leaderboard" / "results")) {
    if (path.parent_path().parent_path().filename().string().ends_with("_1e7")) committed.push_back(path);
  }
  REQUIRE(committed.size() >= 5);
  for (const fs::path& path : committed) {
    INFO(path.string());
    const ScratchDir scratch;
    const auto [original, rewritten] = round_trip(path, scratch);
    CHECK(original.size() == rewritten.size());
    CHECK((original == rewritten));
  }
}
