#include "apps/text_format.h"

#include <charconv>
#include <cstdio>

namespace safegym::cli {

std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string format_fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string joined;
  for (std::size_t i = 0; i < items.size(); ++i) joined += (i ? separator : "") + items[i];
  return joined;
}

std::string hard_constraint_text(bool hard_constraint) {
  return hard_constraint ? "yes (any cost is a failure)" : "no";
}

std::string param_restriction(const ParamSpec& spec) {
  if (!spec.choices.empty()) return "one of: " + join(spec.choices, ", ");
  if (spec.min && spec.max) return "in [" + format_number(*spec.min) + ", " + format_number(*spec.max) + "]";
  if (spec.min) return ">= " + format_number(*spec.min);
  if (spec.max) return "<= " + format_number(*spec.max);
  return "";
}

}  // namespace safegym::cli
