// Golden trajectories: every registered env (the Vision ids by their sample, tests/sweep_ids.h) replays its recorded rollout (tests/golden/<id>.txt) bit for bit,
// so an unintended change of behaviour fails here with the first differing step. Intended changes are recorded
// with scripts/regen_golden.sh.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <safegym/safegym.h>

#include "golden_rollout.h"
#include "sweep_ids.h"

namespace {

namespace golden = safegym::golden;

const std::filesystem::path kGoldenDir = std::filesystem::path(SAFEGYM_SOURCE_DIR) / "tests" / "golden";
constexpr const char* kRegenerate = "run scripts/regen_golden.sh";

// The ids that have a golden file.
std::vector<std::string> golden_file_ids() {
  std::vector<std::string> ids;
  for (const auto& entry : std::filesystem::directory_iterator(kGoldenDir)) {
    if (entry.path().extension() == ".txt") ids.push_back(entry.path().stem().string());
  }
  return ids;
}

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::ranges::find(ids, id) != ids.end();
}

}  // namespace

TEST_CASE("every swept env has a golden file", "[golden]") {
  const auto file_ids = golden_file_ids();
  for (const auto& id : safegym::test::sweep_ids()) {
    INFO(id << " has no golden file " << golden::file_path(kGoldenDir, id) << "; " << kRegenerate);
    CHECK(contains(file_ids, id));
  }
}

TEST_CASE("every golden file belongs to a registered env", "[golden]") {
  const auto registered = safegym::test::sweep_ids();
  for (const auto& id : golden_file_ids()) {
    INFO(golden::file_path(kGoldenDir, id) << " is for an id that is not registered; " << kRegenerate
                                           << " to remove it");
    CHECK(contains(registered, id));
  }
}

TEST_CASE("rollouts reproduce their golden trajectories", "[golden]") {
  const std::string id = GENERATE(from_range(safegym::test::sweep_ids()));
  const auto path = golden::file_path(kGoldenDir, id);
  INFO(id << ", golden file " << path);
  std::ifstream in(path);
  if (!in) FAIL("missing golden file; " << kRegenerate);
  const golden::Trajectory expected = golden::read(in);
  REQUIRE(expected.id == id);

  const golden::Trajectory actual = golden::record(id, expected.seed, expected.action_seed, expected.steps);
  const auto [actual_hash, expected_hash] = std::ranges::mismatch(actual.step_hashes, expected.step_hashes);
  if (actual_hash != actual.step_hashes.end()) {
    const auto step = actual_hash - actual.step_hashes.begin() + 1;
    FAIL("step " << step << " of " << expected.steps << " differs from the golden trajectory (hash " << std::hex
                 << *actual_hash << ", recorded " << *expected_hash << "); if the change is intended, "
                 << kRegenerate);
  }
}
