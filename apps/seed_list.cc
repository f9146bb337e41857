#include "apps/seed_list.h"

#include <charconv>
#include <unordered_set>

#include "apps/commands.h"

namespace safegym::cli {
namespace {

// More seeds than this, in one range or in all, is a typo, not a sweep.
constexpr std::uint64_t kMaxSeeds = 100000;

std::uint64_t parse_seed(const std::string& text, const std::string& whole) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw UsageError("--seeds: '" + text + "' in '" + whole +
                     "' is not a non-negative integer (expected e.g. 0-4 or 0,2,5)");
  }
  return value;
}

}  // namespace

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::unordered_set<std::uint64_t> seen;
  auto add = [&](std::uint64_t seed) {
    if (!seen.insert(seed).second) return;
    if (seeds.size() == kMaxSeeds) {
      throw UsageError("--seeds: '" + text + "' gives more than " + std::to_string(kMaxSeeds) + " seeds");
    }
    seeds.push_back(seed);
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    const std::size_t dash = part.find('-');
    if (dash == std::string::npos) {
      add(parse_seed(part, text));
    } else {
      const std::uint64_t first = parse_seed(part.substr(0, dash), text);
      const std::uint64_t last = parse_seed(part.substr(dash + 1), text);
      if (last < first) throw UsageError("--seeds: range '" + part + "' ends before it starts");
      if (last - first >= kMaxSeeds) throw UsageError("--seeds: range '" + part + "' is too long");
      for (std::uint64_t seed = first; seed <= last; ++seed) add(seed);
    }
    start = comma + 1;
  }
  return seeds;
}

}  // namespace safegym::cli
