// Rewrites the golden trajectories: one file per swept env (tests/sweep_ids.h) in the given directory, and removes the files
// of ids that are no longer registered. Run through scripts/regen_golden.sh, only when behaviour changes on
// purpose.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "golden_rollout.h"
#include "sweep_ids.h"

namespace {

void write_golden_files(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::vector<std::string> ids = safegym::test::sweep_ids();
  for (const auto& id : ids) {
    const auto path = safegym::golden::file_path(dir, id);
    std::ofstream out(path);
    safegym::golden::write(safegym::golden::record(id), out);
    if (!out) throw std::runtime_error("cannot write " + path.string());
    std::cout << "wrote " << path.string() << "\n";
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto& path = entry.path();
    if (path.extension() != ".txt" || std::ranges::find(ids, path.stem().string()) != ids.end()) continue;
    std::filesystem::remove(path);
    std::cout << "removed " << path.string() << " (no such env is registered)\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " GOLDEN_DIR\n";
    return 2;
  }
  try {
    write_golden_files(argv[1]);
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
