#include <safegym/params.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace safegym {
namespace {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

std::string valid_keys(const std::vector<ParamSpec>& specs) {
  if (specs.empty()) return "this env takes no parameters";
  std::string keys = "valid keys: ";
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (i) keys += ", ";
    keys += specs[i].name;
  }
  return keys;
}

[[noreturn]] void fail(const std::string& context, const std::string& message) {
  throw std::invalid_argument(context + ": " + message);
}

void check_restrictions(const ParamSpec& spec, const ParamValue& value, const std::string& context) {
  if (spec.type == ParamType::Int || spec.type == ParamType::Double) {
    const double number = spec.type == ParamType::Int ? static_cast<double>(std::get<std::int64_t>(value))
                                                      : std::get<double>(value);
    if (!std::isfinite(number)) fail(context, "parameter '" + spec.name + "' must be finite, got " + to_string(value));
    if ((spec.min && number < *spec.min) || (spec.max && number > *spec.max)) {
      std::ostringstream range;
      range << "[" << (spec.min ? to_string(*spec.min) : "-inf") << ", " << (spec.max ? to_string(*spec.max) : "inf")
            << "]";
      fail(context, "parameter '" + spec.name + "' = " + to_string(value) + " is outside " + range.str());
    }
  }
  if (spec.type == ParamType::String && !spec.choices.empty()) {
    const auto& text = std::get<std::string>(value);
    for (const auto& choice : spec.choices) {
      if (choice == text) return;
    }
    std::string choices;
    for (const auto& choice : spec.choices) choices += (choices.empty() ? "" : ", ") + choice;
    fail(context, "parameter '" + spec.name + "' = '" + text + "' is not one of: " + choices);
  }
}

// Bring a given value to the declared type, or fail naming both types.
ParamValue coerce(const ParamSpec& spec, const ParamValue& value, const std::string& context) {
  const bool is_int = std::holds_alternative<std::int64_t>(value);
  switch (spec.type) {
    case ParamType::Bool:
      if (std::holds_alternative<bool>(value)) return value;
      break;
    case ParamType::Int:
      if (is_int) return value;
      break;
    case ParamType::Double:
      if (std::holds_alternative<double>(value)) return value;
      if (is_int) return static_cast<double>(std::get<std::int64_t>(value));
      break;
    case ParamType::String:
      if (std::holds_alternative<std::string>(value)) return value;
      break;
  }
  static const char* kGivenTypes[] = {"bool", "int", "double", "string"};
  fail(context, "parameter '" + spec.name + "' expects " + type_name(spec.type) + ", got " +
                    kGivenTypes[value.index()] + " " + to_string(value));
}

}  // namespace

const char* type_name(ParamType type) {
  switch (type) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
  }
  return "?";
}

std::string to_string(const ParamValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) {
    std::ostringstream out;
    out.precision(17);
    out << *d;
    std::string text = out.str();
    // Keep a double recognisable as one when it is written back into an id string.
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    return text;
  }
  return std::get<std::string>(value);
}

ParsedId parse_id(const std::string& text) {
  // Ids and parameters are printable text; a control byte (a NUL above all) would also cut every message that
  // quotes the id short, so it is refused first, with the text shown escaped (found by tests/fuzz/fuzz_env_id).
  for (std::size_t at = 0; at < text.size(); ++at) {
    const auto byte = static_cast<unsigned char>(text[at]);
    if (byte < 0x20 || byte == 0x7f) {
      std::string shown;
      for (const char c : text.substr(0, 60)) {
        const auto b = static_cast<unsigned char>(c);
        char escaped[5];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", b);
        shown += (b < 0x20 || b == 0x7f) ? std::string(escaped) : std::string(1, c);
      }
      char where[64];
      std::snprintf(where, sizeof where, "control character \\x%02x at offset %zu", byte, at);
      throw std::invalid_argument("env id '" + shown + (text.size() > 60 ? "...'" : "'") + " contains the " +
                                  where + "; ids and parameters are printable text");
    }
  }
  ParsedId parsed;
  const auto open = text.find('(');
  if (open == std::string::npos) {
    if (text.find(')') != std::string::npos) fail(text, "unbalanced ')' in env id");
    parsed.id = trim(text);
    return parsed;
  }
  if (text.back() != ')') fail(text, "env id with parameters must end with ')', as in Name-v0(key=value,...)");
  parsed.id = trim(text.substr(0, open));
  const std::string body = text.substr(open + 1, text.size() - open - 2);
  if (body.find_first_of("()") != std::string::npos) fail(text, "nested parentheses are not allowed in parameters");
  std::stringstream items(body);
  std::string item;
  while (std::getline(items, item, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) fail(parsed.id, "parameter '" + item + "' must be written key=value");
    const std::string key = trim(item.substr(0, eq));
    if (key.empty()) fail(parsed.id, "parameter '" + item + "' has no key");
    if (!parsed.raw_params.emplace(key, trim(item.substr(eq + 1))).second) {
      fail(parsed.id, "parameter '" + key + "' is given twice");
    }
  }
  return parsed;
}

ParamValue parse_value(const ParamSpec& spec, const std::string& text, const std::string& context) {
  auto bad = [&]() -> ParamValue {
    fail(context, "parameter '" + spec.name + "' expects " + type_name(spec.type) + ", got '" + text + "'");
  };
  switch (spec.type) {
    case ParamType::Bool:
      if (text == "true" || text == "True" || text == "1") return true;
      if (text == "false" || text == "False" || text == "0") return false;
      return bad();
    case ParamType::Int: {
      if (text.empty()) return bad();
      char* end = nullptr;
      errno = 0;
      const long long value = std::strtoll(text.c_str(), &end, 10);
      if (*end != '\0' || errno == ERANGE) return bad();
      return static_cast<std::int64_t>(value);
    }
    case ParamType::Double: {
      if (text.empty()) return bad();
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (*end != '\0') return bad();
      return value;
    }
    case ParamType::String:
      return text;
  }
  return bad();
}

Params resolve_params(const std::vector<ParamSpec>& specs, const Params& given, const std::string& context) {
  for (const auto& [key, value] : given) {
    bool known = false;
    for (const auto& spec : specs) known = known || spec.name == key;
    if (!known) fail(context, "unknown parameter '" + key + "'; " + valid_keys(specs));
  }
  Params resolved;
  for (const auto& spec : specs) {
    const auto it = given.find(spec.name);
    ParamValue value = it == given.end() ? spec.default_value : coerce(spec, it->second, context);
    check_restrictions(spec, value, context);
    resolved.emplace(spec.name, std::move(value));
  }
  return resolved;
}

}  // namespace safegym
