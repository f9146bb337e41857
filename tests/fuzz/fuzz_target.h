// What every fuzz target shares (tests/fuzz/, scripts/fuzz.sh). A parser fed any bytes must return or throw one of
// the errors its interface documents, with a message; anything else (another exception type, an empty message, a
// crash, a sanitizer report, a hang) is a bug libFuzzer reports. Inputs that a parser reads from a file are written
// to a scratch file first, so the whole read path (open, read, checksum, parse) is exercised.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace safegym::fuzz {

// Run `parse`; an exception of type Documented with a non-empty message is a clean refusal.
template <typename Documented, typename Parse>
void expect_clean(Parse&& parse) {
  try {
    parse();
  } catch (const Documented& error) {
    if (std::string_view(error.what()).empty()) {
      std::fputs("refused with an empty message\n", stderr);
      std::abort();
    }
  }
}

// A scratch file of this process holding `bytes`, under $TMPDIR (default /tmp); its path ends with `suffix`.
inline std::string scratch_file(std::string_view bytes, const std::string& suffix) {
  const char* directory = std::getenv("TMPDIR");
  const std::string path = std::string(directory ? directory : "/tmp") + "/safegym_fuzz_" +
                           std::to_string(::getpid()) + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace safegym::fuzz
