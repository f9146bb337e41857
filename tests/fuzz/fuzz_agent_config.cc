// An agent config as `safegym train --config FILE --set k=v` reads it: the first byte picks the algorithm, lines
// starting with "--set " are assignments, the rest is the YAML file (baselines/config/agent_config.h).
#include <sstream>
#include <vector>

#include "baselines/config/agent_config.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> algorithms = safegym::baselines::configured_algorithms();
  if (size == 0 || algorithms.empty()) return 0;
  const std::string& algorithm = algorithms[data[0] % algorithms.size()];
  std::istringstream lines(std::string(safegym::fuzz::as_text(data + 1, size - 1)));
  std::string file, line;
  std::vector<std::string> assignments;
  while (std::getline(lines, line)) {
    if (line.rfind("--set ", 0) == 0) {
      assignments.push_back(line.substr(6));
    } else {
      file += line + "\n";
    }
  }
  const std::string path = safegym::fuzz::scratch_file(file, ".yaml");
  // invalid_argument for a bad key, value or assignment; runtime_error for an unreadable or invalid file.
  safegym::fuzz::expect_clean<std::invalid_argument>([&] {
    safegym::fuzz::expect_clean<std::runtime_error>(
        [&] { safegym::baselines::resolve_config(algorithm, path, assignments); });
  });
  return 0;
}
