#include "harness/state_archive.h"

#include <stdexcept>

namespace safegym::harness {

void StateArchive::expect_string(const std::string& expected, std::string_view noun) {
  std::string stored = expected;
  string(stored);
  if (loading() && stored != expected) fail("a '" + stored + "' " + std::string(noun) + ", expected '" + expected + "'");
}

void StateSaver::fail(const std::string& message) const {
  throw std::logic_error("StateSaver::fail while saving: " + message);
}

}  // namespace safegym::harness
