// Where the `safegym` command finds its data files by default: <the executable's folder>/../share/safegym/NAME,
// the same relative place in the build tree (build/share/safegym/, copied by leaderboard/CMakeLists.txt) and in an
// install (<prefix>/share/safegym/). Flags (--reference, --published) override it; nothing points into the sources.
#pragma once

#include <string>

namespace safegym::cli {

// The folder NAME ("reference" or "published") of the command's data.
std::string default_data_dir(const std::string& name);

}  // namespace safegym::cli
