#include "apps/data_dir.h"

#include <filesystem>
#include <system_error>

namespace safegym::cli {

std::string default_data_dir(const std::string& name) {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  // Without /proc (not Linux), fall back to the working directory's share/safegym/: the flags say where otherwise.
  const std::filesystem::path base = error ? std::filesystem::path("share") : executable.parent_path() / ".." / "share";
  return (base / "safegym" / name).lexically_normal().string();
}

}  // namespace safegym::cli
