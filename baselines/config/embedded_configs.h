// The YAML files of baselines/configs/, compiled in by cmake/embed_text_files.cmake (the generated source lives in
// the build tree), so an agent's defaults need no file at run time.
#pragma once

#include <span>
#include <string_view>
#include <utility>

namespace safegym::baselines {

// {file name, e.g. "ppo.yaml", its text}, sorted by name.
std::span<const std::pair<std::string_view, std::string_view>> embedded_config_files();

}  // namespace safegym::baselines
