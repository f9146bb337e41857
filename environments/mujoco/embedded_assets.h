// The MJCF files of assets/, compiled into the library by cmake/embed_text_files.cmake.
#pragma once

#include <span>
#include <string_view>
#include <utility>

namespace safegym {

// The text of an asset by its path relative to assets/ (e.g. "robots/point.xml"); throws std::out_of_range
// naming the path if there is none.
std::string_view embedded_asset(std::string_view path);

// Every asset as {path relative to assets/, text}, sorted by path (the generated source defines it).
std::span<const std::pair<std::string_view, std::string_view>> embedded_asset_files();

}  // namespace safegym
