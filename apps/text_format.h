// Number and text formatting shared by the subcommands' text, table and markdown output.
#pragma once

#include <string>
#include <vector>

#include <safegym/params.h>

namespace safegym::cli {

// The shortest text that reads back as the same double: "0.8", "100", "inf", "-inf".
std::string format_number(double value);
// Fixed-point text with `decimals` digits after the point: "21.67".
std::string format_fixed(double value, int decimals);

std::string join(const std::vector<std::string>& items, const std::string& separator);

// "yes (any cost is a failure)" or "no".
std::string hard_constraint_text(bool hard_constraint);

// The values a parameter accepts beyond its type: "one of: hover, none", ">= 1", "in [0, 1]"; empty if any
// value of the type is accepted.
std::string param_restriction(const ParamSpec& spec);

}  // namespace safegym::cli
