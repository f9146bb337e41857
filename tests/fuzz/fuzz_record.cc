// A JSON result record as `safegym leaderboard`, `score` and `sweep` read it (harness::read_record: parse, checksum,
// every field).
#include "harness/record.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = safegym::fuzz::scratch_file(safegym::fuzz::as_text(data, size), ".json");
  safegym::fuzz::expect_clean<std::runtime_error>([&] { safegym::harness::read_record(path); });
  return 0;
}
