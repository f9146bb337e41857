// A published-reference file as `safegym leaderboard --published DIR` reads it (leaderboard/published.h).
#include <filesystem>

#include "leaderboard/published.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path directory = [] {
    const std::filesystem::path path = safegym::fuzz::scratch_file("", ".published");
    std::filesystem::remove(path);
    std::filesystem::create_directories(path);
    return path;
  }();
  std::ofstream(directory / "reference.json", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  safegym::fuzz::expect_clean<std::runtime_error>([&] { safegym::leaderboard::read_published(directory.string()); });
  return 0;
}
