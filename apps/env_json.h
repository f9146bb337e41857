// JSON forms of the registry metadata (spaces, parameters, specs), shared by `list --json` and `info --json`.
// Infinite bounds are written as the strings "inf" and "-inf" (JSON has no infinity; unlike null they keep
// their sign and convert directly with float() or numpy).
#pragma once

#include <nlohmann/json.hpp>

#include <safegym/env.h>

namespace safegym::cli {

// Objects keep the order their fields are written in, so documents read id first.
using Json = nlohmann::ordered_json;

// {"type": "box", "shape", "low", "high"} or {"type": "discrete", "n"}.
Json space_json(const Space& space);
// The value with its JSON type: bool, integer, number or string.
Json param_value_json(const ParamValue& value);
// {name, type, default, value (of this instance), doc} plus choices, min and max when declared.
Json param_json(const ParamSpec& spec, const ParamValue& value);
// What `list --json` reports per env: id, max_episode_steps, cost_limit, reference_gamma, hard_constraint.
Json spec_summary_json(const EnvSpec& spec);
// The full `info --json` document of a constructed env.
Json env_info_json(const Env& env);

}  // namespace safegym::cli
