// A test that cannot run its check reports "skipped" to ctest, never "passed": skip_test() prints why and ends the
// test program with exit code 77, which every ctest entry discovered from tests/test_*.cc takes as SKIP_RETURN_CODE
// (tests/CMakeLists.txt). ctest runs each test case in its own process, so nothing else is cut short.
#pragma once

#include <cstdlib>
#include <iostream>
#include <string>

namespace safegym::test {

inline constexpr int kSkipReturnCode = 77;

[[noreturn]] inline void skip_test(const std::string& reason) {
  std::cout << "SKIPPED: " << reason << std::endl;
  std::exit(kSkipReturnCode);
}

}  // namespace safegym::test
