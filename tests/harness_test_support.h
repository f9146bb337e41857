// Shared by the tests that run the `safegym` program (test_cli.cc, test_harness_*.cc, ...): a scratch directory,
// running the program with its output captured, reading and writing files, comparing records.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace safegym::harness_test {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "safegym_harness_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Run a shell command line (quote as needed) with stdout and stderr captured in `scratch`.
inline CommandResult run_command(const std::string& command, const ScratchDir& scratch) {
  const std::string out = scratch.file("command.out");
  const std::string err = scratch.file("command.err");
  const int status = std::system((command + " >'" + out + "' 2>'" + err + "'").c_str());
  return CommandResult{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

// The record at `path` without what differs between two runs of the same command: the wall time, and the checksum
// that covers it. Two such records are equal when the runs computed the same.
inline nlohmann::json comparable_record(const fs::path& path) {
  nlohmann::json record = nlohmann::json::parse(read_text(path));
  record.erase("wall_time_seconds");
  record.erase("checksum");
  return record;
}

// `safegym <arguments>`.
inline CommandResult run_safegym(const std::string& arguments, const ScratchDir& scratch) {
  return run_command(std::string("'") + SAFEGYM_CLI + "' " + arguments, scratch);
}

}  // namespace safegym::harness_test
