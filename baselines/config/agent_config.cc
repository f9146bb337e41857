#include "baselines/config/agent_config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "baselines/config/embedded_configs.h"

namespace safegym::baselines {
namespace {

using harness::Json;

constexpr std::string_view kConfigExtension = ".yaml";

// Plain YAML scalars resolved by YAML 1.2's core schema (null, true/false, integers, floats, else a string), so
// `3e-4` is a number and `yes` stays a string; quoted scalars are always strings.
Json plain_scalar(const std::string& text) {
  static const std::regex null_pattern("null|Null|NULL|~|");
  static const std::regex true_pattern("true|True|TRUE");
  static const std::regex false_pattern("false|False|FALSE");
  static const std::regex integer_pattern("[-+]?[0-9]+");
  static const std::regex float_pattern(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  static const std::regex infinity_pattern(R"([-+]?\.(inf|Inf|INF))");
  if (std::regex_match(text, null_pattern)) return nullptr;
  if (std::regex_match(text, true_pattern)) return true;
  if (std::regex_match(text, false_pattern)) return false;
  if (std::regex_match(text, integer_pattern)) {
    long long value = 0;
    const char* begin = text.data() + (text.front() == '+' ? 1 : 0);
    const auto [end, error] = std::from_chars(begin, text.data() + text.size(), value);
    if (error == std::errc() && end == text.data() + text.size()) return value;
  }
  // strtod, not stod: a float beyond the double range ("1e999") is infinity, as YAML readers give it, not an
  // exception (found by tests/fuzz/fuzz_agent_config).
  if (std::regex_match(text, float_pattern)) return std::strtod(text.c_str(), nullptr);
  if (std::regex_match(text, infinity_pattern)) {
    return text.front() == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  }
  return text;
}

Json to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? Json(node.Scalar()) : plain_scalar(node.Scalar());
    case YAML::NodeType::Sequence: {
      Json list = Json::array();
      for (const YAML::Node& item : node) list.push_back(to_json(item));
      return list;
    }
    case YAML::NodeType::Map: {
      Json map = Json::object();
      for (const auto& entry : node) map[entry.first.as<std::string>()] = to_json(entry.second);
      return map;
    }
  }
  return nullptr;
}

// YAML text is UTF-8; a string that is not would fail later, far from where it came in, when the config is
// written out (found by tests/fuzz/fuzz_agent_config).
bool is_utf8(const Json& value) {
  try {
    (void)value.dump();
    return true;
  } catch (const Json::type_error&) {
    return false;
  }
}

// A YAML document that must be a map of keys (an empty document is an empty map). `source` names it in errors.
Json parse_yaml_map(const std::string& text, const std::string& source) {
  // Converting can fail too (a key that is a list), so both are inside the try.
  Json parsed;
  try {
    parsed = to_json(YAML::Load(text));
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(source + ": invalid YAML: " + error.what());
  }
  if (!is_utf8(parsed)) throw std::runtime_error(source + ": not valid UTF-8 text (YAML files are UTF-8)");
  if (parsed.is_null()) return Json::object();
  if (!parsed.is_object()) throw std::runtime_error(source + ": expected a map of `key: value` lines");
  return parsed;
}

std::string type_name(const Json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return "a boolean";
  if (value.is_number_integer()) return "an integer";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "a list";
  return "a map";
}

// What `given` becomes where `expected` is the default's value, or nullopt if its type does not fit (see the header).
std::optional<Json> fitted(const Json& expected, const Json& given) {
  if (expected.is_null()) {
    if (given.is_null()) return given;
    if (given.is_number()) return Json(given.get<double>());
    return std::nullopt;
  }
  if (expected.is_number_float()) {
    if (given.is_number()) return Json(given.get<double>());
    return std::nullopt;
  }
  if (expected.is_number_integer()) return given.is_number_integer() ? std::optional<Json>(given) : std::nullopt;
  if (expected.is_array()) {
    if (!given.is_array()) return std::nullopt;
    if (expected.empty()) return given;
    Json list = Json::array();
    for (const Json& item : given) {
      std::optional<Json> fitted_item = fitted(expected.front(), item);
      if (!fitted_item) return std::nullopt;
      list.push_back(std::move(*fitted_item));
    }
    return list;
  }
  return given.type() == expected.type() ? std::optional<Json>(given) : std::nullopt;
}

std::string expected_text(const Json& expected) {
  if (expected.is_null()) return "a number or null";
  if (expected.is_number_float()) return "a number";
  if (expected.is_array() && !expected.empty()) return "a list whose items are " + expected_text(expected.front());
  return type_name(expected);
}

std::string joined_keys(const Json& config) {
  std::string keys;
  for (const auto& [key, value] : config.items()) keys += (keys.empty() ? "" : ", ") + key;
  return keys;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read config file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `key=value` with the value parsed as a YAML scalar or flow list.
std::pair<std::string, Json> parse_assignment(const std::string& assignment) {
  if (!is_utf8(Json(assignment))) throw std::invalid_argument("a --set assignment is not valid UTF-8 text");
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw std::invalid_argument("expected key=value, got '" + assignment + "'");
  }
  const std::string key = assignment.substr(0, equals);
  const std::string value = assignment.substr(equals + 1);
  Json parsed;
  try {
    parsed = to_json(YAML::Load(value));
  } catch (const YAML::Exception& error) {
    throw std::invalid_argument("'" + assignment + "': the value is not valid YAML (" + error.what() + ")");
  }
  // UTF-8 text can still decode to a string that is not: yaml-cpp takes text starting with NUL bytes for UTF-16 or
  // UTF-32 (found by tests/fuzz/fuzz_agent_config's long run).
  if (!is_utf8(parsed)) {
    throw std::invalid_argument("--set " + key + ": the value does not read as UTF-8 text (a NUL byte in it?)");
  }
  return {key, parsed};
}

}  // namespace

std::vector<std::string> configured_algorithms() {
  std::vector<std::string> algorithms;
  for (const auto& [file, text] : embedded_config_files()) {
    if (file.ends_with(kConfigExtension)) {
      algorithms.emplace_back(file.substr(0, file.size() - kConfigExtension.size()));
    }
  }
  return algorithms;
}

harness::Json default_config(const std::string& algorithm) {
  const std::string file = algorithm + std::string(kConfigExtension);
  for (const auto& [name, text] : embedded_config_files()) {
    if (name == file) return parse_yaml_map(std::string(text), "baselines/configs/" + file);
  }
  throw std::invalid_argument("no config for algorithm '" + algorithm +
                              "' (configured algorithms: " + joined(configured_algorithms()) + ")");
}

harness::Json merge_config(const std::string& algorithm, const harness::Json& base, const harness::Json& overrides) {
  Json merged = base;
  for (const auto& [key, value] : overrides.items()) {
    if (!base.contains(key)) {
      throw std::invalid_argument(algorithm + ": unknown config key '" + key + "' (valid keys: " + joined_keys(base) +
                                  ")");
    }
    std::optional<Json> fitted_value = fitted(base[key], value);
    if (!fitted_value) {
      throw std::invalid_argument(algorithm + ": config key '" + key + "' expects " + expected_text(base[key]) +
                                  ", given " + type_name(value) + " (" + value.dump() + ")");
    }
    merged[key] = std::move(*fitted_value);
  }
  return merged;
}

harness::Json resolve_config(const std::string& algorithm, const std::string& config_file,
                             const std::vector<std::string>& assignments) {
  Json config = default_config(algorithm);
  if (!config_file.empty()) {
    const Json from_file = parse_yaml_map(read_file(config_file), config_file);
    try {
      config = merge_config(algorithm, config, from_file);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(config_file + ": " + error.what());
    }
  }
  Json assigned = Json::object();
  for (const std::string& assignment : assignments) {
    auto [key, value] = parse_assignment(assignment);
    assigned[key] = std::move(value);
  }
  return merge_config(algorithm, config, assigned);
}

}  // namespace safegym::baselines
