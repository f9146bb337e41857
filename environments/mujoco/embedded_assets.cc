#include "environments/mujoco/embedded_assets.h"

#include <stdexcept>
#include <string>

namespace safegym {

std::string_view embedded_asset(std::string_view path) {
  for (const auto& [name, text] : embedded_asset_files()) {
    if (name == path) return text;
  }
  throw std::out_of_range("no embedded asset '" + std::string(path) + "' (assets/ holds the embedded files)");
}

}  // namespace safegym
