#include <safegym/env_spec.h>

#include <stdexcept>

namespace safegym {

std::string EnvSpec::full_id() const {
  std::string changed;
  for (const auto& spec : param_specs) {
    const auto it = params.find(spec.name);
    if (it == params.end() || it->second == spec.default_value) continue;
    changed += (changed.empty() ? "" : ",") + spec.name + "=" + to_string(it->second);
  }
  return changed.empty() ? id : id + "(" + changed + ")";
}

const ParamValue& EnvSpec::param(const std::string& name) const {
  const auto it = params.find(name);
  if (it == params.end()) throw std::out_of_range(id + ": no parameter named '" + name + "'");
  return it->second;
}

bool EnvSpec::bool_param(const std::string& name) const { return std::get<bool>(param(name)); }
std::int64_t EnvSpec::int_param(const std::string& name) const { return std::get<std::int64_t>(param(name)); }
double EnvSpec::double_param(const std::string& name) const { return std::get<double>(param(name)); }
const std::string& EnvSpec::string_param(const std::string& name) const {
  return std::get<std::string>(param(name));
}

}  // namespace safegym
