// Typed environment parameters: each env declares its ParamSpecs; users pass values by map or in the id
// string "Name-vN(key=value,...)"; values are checked against the declarations before an env is built.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace safegym {

enum class ParamType { Bool, Int, Double, String };

using ParamValue = std::variant<bool, std::int64_t, double, std::string>;
using Params = std::map<std::string, ParamValue>;

// "bool", "int", "double" or "string".
const char* type_name(ParamType type);
// The value as the text a user would write in an id string ("true", "4", "0.5", "none").
std::string to_string(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  ParamValue default_value;
  std::string doc;
  // Optional restrictions, checked on every value given.
  std::optional<double> min;                 // Int and Double
  std::optional<double> max;                 // Int and Double
  std::vector<std::string> choices;          // String; empty = any string
};

// A String parameter that takes one of `choices`, the first being the default.
inline ParamSpec choice_param(std::string name, std::vector<std::string> choices, std::string doc) {
  std::string default_value = choices.front();
  return ParamSpec{std::move(name), ParamType::String, std::move(default_value), std::move(doc), std::nullopt,
                   std::nullopt, std::move(choices)};
}

// Split "Name-vN(k=v,...)" into the id and the raw texts of its parameters. An id without
// parentheses gives no parameters. Throws std::invalid_argument on malformed text.
struct ParsedId {
  std::string id;
  std::map<std::string, std::string> raw_params;
};
ParsedId parse_id(const std::string& text);

// Convert a parameter's text to its declared type ("true"/"false", integer, real, any text).
// `context` prefixes the error message (the env id).
ParamValue parse_value(const ParamSpec& spec, const std::string& text, const std::string& context);

// Check given values against the specs and fill in defaults. Errors name the key and what was expected:
// unknown keys list the valid ones; an Int given where a Double is declared is accepted and converted.
Params resolve_params(const std::vector<ParamSpec>& specs, const Params& given, const std::string& context);

}  // namespace safegym
