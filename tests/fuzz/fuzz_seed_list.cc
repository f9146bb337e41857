// `--seeds` text of `safegym score`, `sweep` and `evaluate`: "0-4", "0,2,5", "0-2,7" (apps/seed_list.h).
#include "apps/commands.h"
#include "apps/seed_list.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(safegym::fuzz::as_text(data, size));
  safegym::fuzz::expect_clean<safegym::cli::UsageError>([&] { safegym::cli::parse_seed_list(text); });
  return 0;
}
