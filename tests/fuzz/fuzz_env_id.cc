// make()'s text: "Name-vN" or "Name-vN(key=value,...)", parsed, looked up and resolved against the registered
// parameter specs (safegym::resolve_spec: everything make() does before it builds the env).
#include <safegym/safegym.h>

#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(safegym::fuzz::as_text(data, size));
  safegym::fuzz::expect_clean<std::invalid_argument>([&] { safegym::resolve_spec(text); });
  return 0;
}
