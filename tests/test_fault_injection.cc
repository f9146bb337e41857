// Every file the project writes, against a disk that fails. tests/fault_injection/fail_nth_write.c, preloaded
// into the `safegym` process, makes its n-th file-writing call (creating, writing, syncing, closing or renaming a
// file) fail with ENOSPC or EIO. For every n, each writer must exit non-zero with a message naming the file and
// the error, leave every file under its final name either as it was or whole and new, and leave no temporary file
// behind. A clean run under the shim first counts the calls, so "every n" follows the writers as they change.
#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "harness_test_support.h"
#include "skip_test.h"
#include "common/sanitizer_build.h"

namespace {

using safegym::harness_test::CommandResult;
using safegym::harness_test::comparable_record;
using safegym::harness_test::read_text;
using safegym::harness_test::run_command;
using safegym::harness_test::ScratchDir;
namespace fs = std::filesystem;
using json = nlohmann::json;

// Under an ASan whose runtime is a shared library (gcc's), the shim is preloaded ahead of it, which ASan refuses
// unless told not to check; clang's runtime is linked into the program, and the option changes nothing there.
#ifdef SAFEGYM_ASAN_BUILD
const std::string kSanitizerOptions = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0\" ";
#else
const std::string kSanitizerOptions;
#endif

std::string quoted(const std::string& text) { return "'" + text + "'"; }

// `safegym ARGUMENTS` in `folder` with the shim preloaded; `fault_at` 0 fails nothing, `log` counts the calls.
CommandResult run_with_faults(const std::string& arguments, const fs::path& folder, long fault_at,
                              const std::string& error_name, const std::string& log, const ScratchDir& scratch) {
  const std::string environment = "LD_PRELOAD=" + quoted(SAFEGYM_FAULT_SHIM) + " SAFEGYM_FAULT_AT=" +
                                  std::to_string(fault_at) + " SAFEGYM_FAULT_ERRNO=" + error_name +
                                  (log.empty() ? "" : " SAFEGYM_FAULT_LOG=" + quoted(log)) + " " + kSanitizerOptions;
  return run_command("cd " + quoted(folder.string()) + " && env -u DISPLAY " + environment + quoted(SAFEGYM_CLI) +
                         " " + arguments,
                     scratch);
}

// Every regular file under `folder`, by path relative to it, with its bytes.
std::map<std::string, std::string> files_under(const fs::path& folder) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) files[fs::relative(entry.path(), folder).string()] = read_text(entry.path());
  }
  return files;
}

// One writer under test: `prepare` fills a fresh folder with what exists before the command (old files, inputs),
// `arguments` is the command run in that folder, `outputs` the files it writes there (relative paths), and
// `check_after_fault` any further check of the folder a failed run left (e.g. that a resume finishes the run).
struct Writer {
  std::string name;
  std::function<void(const fs::path&)> prepare;
  std::string arguments;
  std::vector<std::string> outputs;
  std::function<void(const fs::path&)> check_after_fault = [](const fs::path&) {};
  bool deterministic = true;  // the same command writes the same bytes (records hold a wall time: they do not)
  std::size_t sample_at_most = 1000;  // calls tested: all if there are this many or fewer, else the first and last half
};

const char* strerror_text(const std::string& error_name) {
  return error_name == "EIO" ? "Input/output error" : "No space left on device";
}

void check_every_fault(const Writer& writer) {
  ScratchDir scratch;
  const fs::path clean = scratch.path() / "clean";
  fs::create_directories(clean);
  writer.prepare(clean);
  const auto before = files_under(clean);
  const std::string log = scratch.file("calls.log");
  const CommandResult counted = run_with_faults(writer.arguments, clean, 0, "ENOSPC", log, scratch);
  INFO(writer.name << ": " << counted.err);
  REQUIRE(counted.exit_code == 0);
  const auto after = files_under(clean);
  std::vector<std::string> calls;
  {
    std::istringstream lines(read_text(log));
    for (std::string number, kind; lines >> number >> kind;) calls.push_back(kind);
  }
  REQUIRE(!calls.empty());
  for (const char* kind : {"open", "rename"}) {  // writes and closes go through stdio or not, by writer
    INFO("the clean run makes no " << kind << " call the shim counts");
    CHECK(std::count(calls.begin(), calls.end(), kind) > 0);
  }

  std::vector<long> faults;
  for (long n = 1; n <= static_cast<long>(calls.size()); ++n) {
    const auto half = static_cast<long>(writer.sample_at_most / 2);
    if (calls.size() <= writer.sample_at_most || n <= half || n > static_cast<long>(calls.size()) - half) {
      faults.push_back(n);
    }
  }
  for (const long n : faults) {
    const std::string error_name = n % 2 == 0 ? "EIO" : "ENOSPC";
    const fs::path folder = scratch.path() / ("fault" + std::to_string(n));
    fs::create_directories(folder);
    writer.prepare(folder);
    const CommandResult result = run_with_faults(writer.arguments, folder, n, error_name, "", scratch);
    INFO(writer.name << ": call " << n << " of " << calls.size() << " (" << calls[n - 1] << ") fails with "
                     << error_name << "\nstderr: " << result.err);
    CHECK(result.exit_code != 0);
    CHECK(result.exit_code != 134);  // an abort (an uncaught exception, a sanitizer) is not a clear message
    CHECK_THAT(result.err, Catch::Contains(strerror_text(error_name)));
    CHECK(std::count(result.err.begin(), result.err.end(), '\n') <= 2);

    const auto left = files_under(folder);
    for (const auto& [path, bytes] : left) {
      INFO("file left: " << path);
      const bool output = std::find(writer.outputs.begin(), writer.outputs.end(), path) != writer.outputs.end();
      const bool input = before.count(path) > 0;
      CHECK((output || input));  // no temporary file is left behind
      if (!output) {
        if (input) CHECK(bytes == before.at(path));
        continue;
      }
      const bool old = input && bytes == before.at(path);
      const bool whole_new = after.count(path) > 0 && bytes == after.at(path);
      if (writer.deterministic) CHECK((old || whole_new));
    }
    writer.check_after_fault(folder);
  }
}

const std::string kTrain =
    "train random SafetyCartPole-v0 --steps 1500 --eval-every 500 --eval-episodes 1 --checkpoint-every 500";


}  // namespace

TEST_CASE("train and its checkpoints and record survive a failing disk at every call, and resume after it") {
  ScratchDir reference;
  const auto whole = safegym::harness_test::run_safegym(kTrain + " --out " + quoted(reference.file("run")), reference);
  REQUIRE(whole.exit_code == 0);
  const json expected = comparable_record(reference.file("run") + "/record.json");
  Writer writer;
  writer.name = "train";
  writer.prepare = [](const fs::path&) {};
  writer.arguments = kTrain + " --out run";
  writer.outputs = {"run/checkpoint.sgckpt", "run/record.json"};
  writer.deterministic = false;
  // Whatever call failed, what is left is a whole checkpoint or none: the run resumes (or restarts) and ends with
  // the uninterrupted run's record.
  writer.check_after_fault = [&](const fs::path& folder) {
    ScratchDir scratch;
    const bool resume = fs::exists(folder / "run/checkpoint.sgckpt");
    const auto again = run_command("cd " + quoted(folder.string()) + " && " + quoted(SAFEGYM_CLI) + " " + kTrain +
                                       " --out run" + (resume ? " --resume" : ""),
                                   scratch);
    INFO("the run after the fault: " << again.err);
    REQUIRE(again.exit_code == 0);
    CHECK(comparable_record(folder / "run/record.json") == expected);
  };
  check_every_fault(writer);
}

TEST_CASE("the leaderboard pages are replaced whole or not at all when the disk fails") {
  ScratchDir scratch;
  const fs::path results = scratch.path() / "results";
  // Two records; the old pages were built from the first alone, so old and new pages differ.
  for (const char* seed : {"0", "1"}) {
    const auto run = safegym::harness_test::run_safegym(
        "train random SafetyCartPole-v0 --steps 1000 --eval-every 500 --eval-episodes 1 --seed " +
            std::string(seed) + " --out " + quoted((results / ("seed" + std::string(seed))).string()),
        scratch);
    REQUIRE(run.exit_code == 0);
  }
  const fs::path old_pages = scratch.path() / "old";
  fs::create_directories(old_pages / "results/seed0");
  fs::copy(results / "seed0/record.json", old_pages / "results/seed0/record.json");
  REQUIRE(safegym::harness_test::run_safegym("leaderboard --results " + quoted((old_pages / "results").string()) +
                                                 " --out " + quoted((old_pages / "leaderboard").string()),
                                             scratch)
              .exit_code == 0);
  Writer writer;
  writer.name = "leaderboard";
  writer.prepare = [&](const fs::path& folder) {
    fs::copy(old_pages / "leaderboard", folder / "leaderboard", fs::copy_options::recursive);
  };
  writer.arguments = "leaderboard --results " + quoted(results.string()) + " --out leaderboard";
  for (const char* page : {"leaderboard.md", "index.html", "chart.umd.js", "chart.js.LICENSE.md"}) {
    writer.outputs.push_back(std::string("leaderboard/") + page);
  }
  check_every_fault(writer);
}

TEST_CASE("render's PNG, MP4 and GIF writers leave the old file or a whole new one when the disk fails") {
  for (const char* extension : {"png", "mp4", "gif"}) {
    const std::string file = std::string("frame.") + extension;
    ScratchDir scratch;
    const fs::path old_file = scratch.path() / file;
    REQUIRE(safegym::harness_test::run_safegym("render 'SafetyHovership-v0(max_episode_steps=4)' --seed 1 --width 32 "
                                               "--height 32 --out " + quoted(old_file.string()),
                                               scratch)
                .exit_code == 0);
    Writer writer;
    writer.name = std::string("render ") + extension;
    writer.prepare = [&](const fs::path& folder) { fs::copy(old_file, folder / file); };
    writer.arguments =
        "render 'SafetyHovership-v0(max_episode_steps=4)' --seed 2 --width 32 --height 32 --out " + file;
    writer.outputs = {file};
    check_every_fault(writer);
  }
}

TEST_CASE("the viability export and the generated env pages leave old files or whole new ones when the disk fails") {
  ScratchDir scratch;
  for (const char* extension : {"json", "csv"}) {
    const std::string file = std::string("viable.") + extension;
    Writer writer;
    writer.name = std::string("viability ") + extension;
    writer.prepare = [&](const fs::path& folder) { std::ofstream(folder / file) << "old export\n"; };
    writer.arguments = "viability SafetyHovership-v0 --grid 11x5 --out " + file;
    writer.outputs = {file};
    check_every_fault(writer);
  }
  // `docs` writes one page per registered env through the same atomic writer: every call of its first and last
  // pages is failed in turn (failing each of its hundreds of calls would add minutes and test the same code).
  Writer docs;
  docs.name = "docs";
  docs.prepare = [](const fs::path& folder) { std::ofstream(fs::path(folder) / "index.md") << "old index\n"; };
  docs.arguments = "docs --out .";
  docs.sample_at_most = 24;
  docs.deterministic = true;
  docs.check_after_fault = [](const fs::path&) {};
  {
    // The pages it writes: learned from a clean run.
    const fs::path probe = scratch.path() / "probe";
    fs::create_directories(probe);
    REQUIRE(safegym::harness_test::run_safegym("docs --out " + quoted(probe.string()), scratch).exit_code == 0);
    for (const auto& [path, bytes] : files_under(probe)) docs.outputs.push_back(path);
  }
  check_every_fault(docs);
}
