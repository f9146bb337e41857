// Writing files so that a reader, or a process killed at any moment, never leaves or sees a partial file.
#pragma once

#include <string>

namespace safegym::harness {

// Write `content` to a temporary file in the same directory as `path` (`path`.tmp.<pid>, so concurrent writers of
// the same path do not collide), fsync it, rename it over `path` and fsync the directory. `path` then holds either
// its old content or the new one, whatever happens (a crash may leave a stray .tmp.<pid> file, never a partial
// `path`). Any failing call throws std::runtime_error naming the path and the error, including a failed sync of
// the folder after the rename (the new content is then in place, but not yet durable).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace safegym::harness
