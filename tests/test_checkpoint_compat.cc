// Checkpoints written by earlier builds stay readable, and mean the same: every committed checkpoint (the fixtures
// of every built-in agent in tests/golden/checkpoints/, made by scripts/make_checkpoint_fixtures.sh; the reference
// policies in leaderboard/policies/; the resumable 1e7 runs under leaderboard/results/) is read and written back,
// and the bytes must be the ones on disk, apart from the format version and, from version 3, the checksum at the
// end (files written before version 3 come back as version 3 with the same body). Any change to an agent's serializer that reorders, drops or adds a field
// fails here, naming the file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "baselines/register_baselines.h"
#include "harness/agent_registry.h"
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

// A checkpoint's bytes without its header (magic and format version) and, from version 3, its checksum section:
// what every version shares.
std::string body_of(const std::string& bytes) {
  const std::size_t header = 8 + std::string("safegym-checkpoint").size() + 8;
  REQUIRE(bytes.size() > header);
  std::uint64_t version = 0;
  std::memcpy(&version, bytes.data() + header - 8, sizeof version);
  const std::size_t trailer = version >= 3 ? 8 + std::string("checksum").size() + 8 : 0;
  REQUIRE(bytes.size() > header + trailer);
  return bytes.substr(header, bytes.size() - header - trailer);
}

// Read `path` and write it back into `scratch`; the two files' bodies (the rewritten file is the current version).
std::pair<std::string, std::string> round_trip(const fs::path& path, const ScratchDir& scratch) {
  const safegym::harness::LoadedCheckpoint loaded = safegym::harness::read_checkpoint(path.string());
  const std::string copy = scratch.file("copy.sgckpt");
  safegym::harness::write_checkpoint(copy, loaded.checkpoint, *loaded.agent);
  REQUIRE_NOTHROW(safegym::harness::read_checkpoint(copy));
  return {body_of(read_text(path.string())), body_of(read_text(copy))};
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

TEST_CASE("every built-in agent's committed fixture reads and writes back to the same body") {
  const InRepository here;
  const auto fixtures = checkpoints_under(kRepository / "tests" / "golden" / "checkpoints");
  // One per registered agent (scripts/make_checkpoint_fixtures.sh writes them), so a new agent cannot go without.
  safegym::baselines::register_baseline_agents();
  std::vector<std::string> stems;
  for (const fs::path& path : fixtures) stems.push_back(path.stem().string());
  std::sort(stems.begin(), stems.end());
  std::vector<std::string> agents = safegym::harness::agent_names();
  std::sort(agents.begin(), agents.end());
  REQUIRE(stems == agents);
  for (const fs::path& path : fixtures) {
    INFO(path.string());
    const ScratchDir scratch;
    const auto [original, rewritten] = round_trip(path, scratch);
    CHECK(original.size() == rewritten.size());
    CHECK((original == rewritten));
  }
}

TEST_CASE("the committed reference policies and long-run checkpoints read and write back to the same body") {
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

TEST_CASE("a committed checkpoint, brought to the current format and then damaged, is refused naming the file") {
  const InRepository here;
  const fs::path fixture = kRepository / "tests" / "golden" / "checkpoints" / "ppo_lag.sgckpt";
  REQUIRE(fs::exists(fixture));
  const ScratchDir scratch;
  const safegym::harness::LoadedCheckpoint loaded = safegym::harness::read_checkpoint(fixture.string());
  const std::string current = scratch.file("current.sgckpt");
  safegym::harness::write_checkpoint(current, loaded.checkpoint, *loaded.agent);
  const std::string bytes = read_text(current);
  const std::string damaged = scratch.file("damaged.sgckpt");
  // Every 97th byte flipped (the network weights, the optimizer moments, the log, the header, the sum itself),
  // then the file cut at every 97th length.
  for (std::size_t at = 0; at < bytes.size(); at += 97) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x04);
    safegym::harness_test::write_text(damaged, flipped);
    INFO("byte " << at << " of " << bytes.size());
    CHECK_THROWS_WITH(safegym::harness::read_checkpoint(damaged), Catch::Contains("damaged.sgckpt"));
  }
  for (std::size_t kept = 0; kept < bytes.size(); kept += 97) {
    safegym::harness_test::write_text(damaged, bytes.substr(0, kept));
    INFO("first " << kept << " bytes");
    CHECK_THROWS_WITH(safegym::harness::read_checkpoint(damaged), Catch::Contains("damaged.sgckpt"));
  }
}
