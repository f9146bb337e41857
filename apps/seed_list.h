// `--seeds` text: a range "0-4", a list "0,2,5", or both "0-2,7".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace safegym::cli {

// The seeds in the order given, duplicates removed. Throws UsageError naming the bad part.
std::vector<std::uint64_t> parse_seed_list(const std::string& text);

}  // namespace safegym::cli
