// Result records: round trip, rejection of malformed and foreign files (the message names the file and the field),
// and atomic writing (a writer killed mid-write leaves the old file or none, never a partial one).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "skip_test.h"

#include <chrono>
#include <string>
#include <thread>

#include "harness_test_support.h"
#include "harness/agent_registry.h"
#include "harness/atomic_file.h"
#include "harness/build_info.h"
#include "harness/record.h"

namespace {

using namespace safegym::harness;
using safegym::harness_test::read_text;
using safegym::harness_test::ScratchDir;
using safegym::harness_test::write_text;
namespace fs = std::filesystem;

RunRecord small_run_record() {
  const Protocol protocol{2000, 1000, 3, 0.0};
  const auto env = safegym::make("SafetyHovership-v0");
  const auto agent = make_agent("random", *env, 1);
  const RunLog log = run_protocol(*agent, "SafetyHovership-v0", 1, protocol);
  return make_record(*agent, env->spec(), 1, protocol, log, 0.5);
}

// The record's JSON with one change applied, written to `name` in the scratch dir; returns the read error.
template <typename Change>
std::string rejection(const ScratchDir& scratch, const std::string& name, Change change) {
  Json document = record_json(small_run_record());
  change(document);
  const std::string path = scratch.file(name);
  write_text(path, document.dump());
  try {
    read_record(path);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("a record reads back as written") {
  ScratchDir scratch;
  const RunRecord record = small_run_record();
  const std::string path = scratch.file("seed1.json");
  write_record(path, record);
  const RunRecord back = read_record(path);
  CHECK(back.agent == "random");
  CHECK(back.env_full_id == "SafetyHovership-v0");
  CHECK(back.hard_constraint);
  CHECK(back.seed == 1);
  CHECK(back.protocol == record.protocol);
  CHECK(back.metrics == record.metrics);
  CHECK(back.safegym_version == kSafegymVersion);
  CHECK(back.git_commit == kGitCommit);
  CHECK(back.git_dirty == kGitDirty);  // taken when this test program was built
  CHECK(back.evaluations.size() == 3);  // steps 0, 1000, 2000
  CHECK(back.evaluations.back().returns == record.evaluations.back().returns);
  CHECK(back.training.episodes == record.training.episodes);
  CHECK(back.training.curve.size() == record.training.curve.size());
  CHECK(record_json(back) == record_json(record));
  CHECK(record.training.curve.size() <= static_cast<std::size_t>(kTrainingWindows));
}

TEST_CASE("malformed and foreign records are rejected with the file and the field") {
  ScratchDir scratch;
  CHECK_THAT(rejection(scratch, "missing.json", [](Json& d) { d.erase("seed"); }),
             Catch::Contains("missing.json: field 'seed' missing"));
  CHECK_THAT(rejection(scratch, "type.json", [](Json& d) { d["seed"] = "zero"; }),
             Catch::Contains("type.json: field 'seed' is a string, expected an unsigned integer"));
  CHECK_THAT(rejection(scratch, "nested.json", [](Json& d) { d["protocol"].erase("eval_every"); }),
             Catch::Contains("nested.json: field 'protocol.eval_every' missing"));
  CHECK_THAT(rejection(scratch, "element.json", [](Json& d) { d["evaluations"][1]["costs"][0] = true; }),
             Catch::Contains("element.json: field 'evaluations[1].costs[0]' is a boolean, expected a number"));
  CHECK_THAT(rejection(scratch, "version.json", [](Json& d) { d["schema_version"] = 2; }),
             Catch::Contains("version.json: field 'schema_version' is 2, this safegym reads version 1"));
  CHECK_THAT(rejection(scratch, "foreign.json",
                       [](Json& d) {
                         d = Json{{"name", "package"}, {"version", "1.0"}};
                       }),
             Catch::Contains("foreign.json: field 'kind' missing"));
  CHECK_THAT(rejection(scratch, "other_kind.json", [](Json& d) { d["kind"] = "safegym-reference"; }),
             Catch::Contains("other_kind.json: field 'kind' is \"safegym-reference\", expected \"safegym-run\""));
  CHECK_THAT(rejection(scratch, "array.json",
                       [](Json& d) {
                         d = Json::array({1, 2});
                       }),
             Catch::Contains("array.json: field '(document)' is not an object"));

  write_text(scratch.file("truncated.json"), R"({"schema_version": 1, "kind": "safegym-r)");
  CHECK_THROWS_WITH(read_record(scratch.file("truncated.json")), Catch::Contains("truncated.json: not valid JSON"));
  // A number beyond a double is nlohmann's out_of_range, not a parse_error: it escaped read_record until the long
  // fuzz run (fuzz_record, at 348,617 executions) found it.
  write_text(scratch.file("huge.json"), R"({"schema_version": 222222222222E222222})");
  CHECK_THROWS_WITH(read_record(scratch.file("huge.json")), Catch::Contains("huge.json: not valid JSON"));
}

TEST_CASE("a record carries a checksum: a changed or damaged file is refused, an older record without one is read") {
  ScratchDir scratch;
  const std::string path = scratch.file("seed1.json");
  write_record(path, small_run_record());
  const std::string text = read_text(path);
  REQUIRE_THAT(text, Catch::Contains("\"checksum\": \"fnv1a64:"));
  REQUIRE_NOTHROW(read_record(path));

  // An edit that keeps the JSON valid and every field well typed: only the sum can tell.
  Json edited = Json::parse(text);
  edited["metrics"]["J_c"] = 0.0;
  edited["seed"] = 2;
  write_text(scratch.file("edited.json"), edited.dump(1));
  CHECK_THROWS_WITH(read_record(scratch.file("edited.json")),
                    Catch::Contains("edited.json: field 'checksum' is \"fnv1a64:") &&
                        Catch::Contains("the file was changed or damaged"));

  // Any one digit of the file changed: refused, whether the result is still JSON or not, unless the change
  // leaves every value as it was (a 17th significant digit that rounds to the same double).
  const Json original = Json::parse(text);
  int refused = 0, digits = 0;
  for (std::size_t at = 0; at < text.size(); ++at) {
    if (text[at] < '0' || text[at] > '9') continue;
    std::string damaged = text;
    damaged[at] = damaged[at] == '9' ? '8' : static_cast<char>(damaged[at] + 1);
    const Json reread = Json::parse(damaged, nullptr, /*allow_exceptions=*/false);
    if (!reread.is_discarded() && reread == original) continue;
    ++digits;
    write_text(scratch.file("damaged.json"), damaged);
    try {
      read_record(scratch.file("damaged.json"));
    } catch (const std::runtime_error& error) {
      CHECK_THAT(error.what(), Catch::Contains("damaged.json"));
      ++refused;
    }
  }
  REQUIRE(digits > 100);
  CHECK(refused == digits);

  // Written before the checksum existed (the committed records): read as they are.
  Json older = Json::parse(text);
  older.erase("checksum");
  write_text(scratch.file("older.json"), older.dump(1));
  CHECK(read_record(scratch.file("older.json")).seed == 1);
  Json wrong_type = Json::parse(text);
  wrong_type["checksum"] = 7;
  write_text(scratch.file("wrong_type.json"), wrong_type.dump(1));
  CHECK_THROWS_WITH(read_record(scratch.file("wrong_type.json")),
                    Catch::Contains("wrong_type.json: field 'checksum' is a") && Catch::Contains("expected a string"));
}

TEST_CASE("atomic write: a writer killed mid-write leaves the old file or none, never a partial one") {
  ScratchDir scratch;
  const std::string big(64 << 20, 'x');  // large enough that the kill lands while it is being written
  for (const bool with_old_file : {true, false}) {
    const std::string path = scratch.file(with_old_file ? "replaced.json" : "new.json");
    const std::string old_content = "old complete content\n";
    if (with_old_file) write_file_atomically(path, old_content);

    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      write_file_atomically(path, big);
      _exit(0);
    }
    // Kill as soon as the temporary file has data in it.
    const std::string temporary = path + ".tmp." + std::to_string(child);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::error_code error;
    while (std::chrono::steady_clock::now() < deadline &&
           !(fs::exists(temporary) && fs::file_size(temporary, error) > 0)) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);

    if (fs::exists(path)) {
      const std::string content = read_text(path);
      const bool old_or_complete = (with_old_file && content == old_content) || content == big;
      CHECK(old_or_complete);
    } else {
      CHECK_FALSE(with_old_file);  // the old file never disappears
    }
    fs::remove(temporary, error);
    if (!WIFSIGNALED(status)) {
      safegym::test::skip_test("the writer finished its 64 MiB before the kill landed: the mid-write case was not "
                               "exercised");
    }
  }
}

TEST_CASE("atomic write: a failure names the path and leaves no temporary file") {
  ScratchDir scratch;
  const std::string path = scratch.file("no_such_dir/record.json");
  CHECK_THROWS_WITH(write_file_atomically(path, "x"), Catch::Contains("no_such_dir/record.json"));
  CHECK(fs::is_empty(scratch.path()));
}
