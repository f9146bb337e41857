// Agent configs: every baseline's defaults live in baselines/configs/<algorithm>.yaml (compiled into the library),
// and a run changes them only through keys those defaults already have, so a typo is an error, not a silent default.
#pragma once

#include <string>
#include <vector>

#include "harness/agent.h"

namespace safegym::baselines {

// The algorithms that have a config file, sorted.
std::vector<std::string> configured_algorithms();

// The compiled-in defaults of `algorithm`. Throws std::invalid_argument listing the algorithms if it has none.
harness::Json default_config(const std::string& algorithm);

// `base` with each key of `overrides` replaced. Throws std::invalid_argument if a key is not in `base` (the message
// names it and lists the valid keys) or if a value's type differs from the default's (a number where an integer is
// expected, a list where a number is, ...). An integer is accepted where a floating-point number is expected, and a
// default of null ("the env's value", e.g. cost_limit) accepts a number or null.
harness::Json merge_config(const std::string& algorithm, const harness::Json& base, const harness::Json& overrides);

// What `safegym train/score` build: defaults, then the YAML file `config_file` (if not empty), then each
// `key=value` of `assignments` (value parsed as YAML: 3e-4, [64, 64], true, tanh). Errors as merge_config, plus
// std::invalid_argument for an assignment without '=' and std::runtime_error for an unreadable or invalid file.
harness::Json resolve_config(const std::string& algorithm, const std::string& config_file,
                             const std::vector<std::string>& assignments);

}  // namespace safegym::baselines
