// The MJCF files of assets/, compiled into the library by cmake/embed_assets.cmake.
#pragma once

#include <string_view>

namespace safegym {

// The text of an asset by its path relative to assets/ (e.g. "robots/point.xml"); throws std::out_of_range
// naming the path if there is none.
std::string_view embedded_asset(std::string_view path);

}  // namespace safegym
