#include "harness/checksum.h"

#include <cstdio>

namespace safegym::harness {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char byte : bytes) {
    hash ^= static_cast<unsigned char>(byte);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string checksum_text(std::string_view bytes) {
  char text[8 + 16 + 1];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return text;
}

}  // namespace safegym::harness
