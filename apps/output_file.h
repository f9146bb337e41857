// Writing the files the subcommands produce.
#pragma once

#include <string>

namespace safegym::cli {

// Write `content` to `path` through `path`.tmp and a rename, so a reader never sees a partial file and a
// failure leaves no file behind (the old one, if any, stays). Throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace safegym::cli
