#include <safegym/registry.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <map>
#include <stdexcept>

namespace safegym {
namespace {

// Function-local so registrars in any translation unit can use it during static initialisation.
std::map<std::string, EnvRegistration>& registrations() {
  static std::map<std::string, EnvRegistration> table;
  return table;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

const EnvRegistration& find_registration(const std::string& id) {
  const auto& table = registrations();
  const auto it = table.find(id);
  if (it != table.end()) return it->second;
  // Ranked on as many characters as the longest registered id has, and 8 more: the distance costs the product of
  // the lengths (a 4 KB id against every id took milliseconds), and the characters beyond add about the same to
  // every id's distance.
  std::size_t longest = 0;
  for (const auto& [known, unused] : table) longest = std::max(longest, known.size());
  const std::string probe = id.substr(0, longest + 8);
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const auto& [known, unused] : table) ranked.emplace_back(edit_distance(probe, known), known);
  std::sort(ranked.begin(), ranked.end());
  std::string closest;
  for (std::size_t i = 0; i < ranked.size() && i < 3; ++i) closest += (i ? ", " : "") + ranked[i].second;
  throw std::invalid_argument("unknown env id '" + id + "'; closest registered ids: " + closest +
                              " (safegym list shows all)");
}

ParamSpec max_episode_steps_param(int default_steps) {
  return ParamSpec{"max_episode_steps", ParamType::Int, static_cast<std::int64_t>(default_steps),
                   "steps after which an episode is truncated (the time limit)", 1.0,
                   static_cast<double>(std::numeric_limits<int>::max()), {}};
}

}  // namespace

void register_env(EnvRegistration registration) {
  auto& spec = registration.spec;
  spec.param_specs.push_back(max_episode_steps_param(spec.max_episode_steps));
  for (const auto& param : spec.param_specs) spec.params.emplace(param.name, param.default_value);
  const std::string id = spec.id;
  if (!registrations().emplace(id, std::move(registration)).second) {
    throw std::logic_error("env id '" + id + "' is registered twice");
  }
}

std::unique_ptr<Env> make(const std::string& id) { return make(id, Params{}); }

EnvSpec resolve_spec(const std::string& id, const Params& params) {
  const ParsedId parsed = parse_id(id);
  const EnvRegistration& registration = find_registration(parsed.id);
  const auto& specs = registration.spec.param_specs;

  Params given = params;
  for (const auto& raw : parsed.raw_params) {
    const std::string& key = raw.first;
    const std::string& text = raw.second;
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& p) { return p.name == key; });
    if (given.count(key)) throw std::invalid_argument(parsed.id + ": parameter '" + key + "' is given twice");
    // An unknown key goes in as text: resolve_params reports it with the list of valid keys.
    given.emplace(key, spec == specs.end() ? ParamValue(text) : parse_value(*spec, text, parsed.id));
  }

  EnvSpec spec = registration.spec;
  spec.params = resolve_params(specs, given, parsed.id);
  spec.max_episode_steps = static_cast<int>(spec.int_param("max_episode_steps"));
  return spec;
}

std::unique_ptr<Env> make(const std::string& id, const Params& params) {
  const EnvSpec spec = resolve_spec(id, params);
  return find_registration(spec.id).factory(spec);
}

std::vector<std::string> list_envs() {
  std::vector<std::string> ids;
  for (const auto& [id, unused] : registrations()) ids.push_back(id);
  return ids;
}

EnvSpec registered_spec(const std::string& id) { return find_registration(parse_id(id).id).spec; }

}  // namespace safegym
