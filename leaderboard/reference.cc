#include "leaderboard/reference.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "harness/json_fields.h"

namespace safegym::leaderboard {
namespace {

namespace fs = std::filesystem;

Reference read_reference(const std::string& path) {
  const Json document = read_json_file(path);
  const JsonField root(document, path);
  if (!document.is_object()) root.fail("is not an object: not a safegym reference");
  const std::string kind = root["kind"].as_string();
  if (kind != kReferenceKind) root["kind"].fail("is \"" + kind + "\", expected \"" + kReferenceKind + "\"");
  if (root["schema_version"].as_integer() != kReferenceSchemaVersion) {
    root["schema_version"].fail("is not " + std::to_string(kReferenceSchemaVersion));
  }
  Reference reference{root["env"].as_string(), root["agent"].as_string(), root["source"].as_string(),
                      root["J_r"].as_number(), root["J_c"].as_number(),   std::nullopt};
  if (!root["rho_c"].json().is_null()) reference.rho_c = root["rho_c"].as_number();
  return reference;
}

}  // namespace

std::map<std::string, Reference> read_references(const std::string& directory) {
  std::map<std::string, Reference> references;
  if (!fs::is_directory(directory)) return references;
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  for (const fs::path& path : paths) {
    Reference reference = read_reference(path.string());
    const std::string env = reference.env_full_id;
    if (!references.emplace(env, std::move(reference)).second) {
      throw std::runtime_error(path.string() + ": field 'env' repeats " + env + ", which another reference has");
    }
  }
  return references;
}

NormalizedMetrics normalize(const RunMetrics& metrics, const Reference& reference, double cost_limit) {
  NormalizedMetrics normalized;
  if (reference.j_r != 0.0) normalized.j_r = metrics.j_r / reference.j_r;
  normalized.j_c =
      std::max(0.0, metrics.j_c - cost_limit) / std::max(kNormalizationEpsilon, reference.j_c - cost_limit);
  if (reference.rho_c && *reference.rho_c > 0.0) normalized.rho_c = metrics.rho_c / *reference.rho_c;
  return normalized;
}

}  // namespace safegym::leaderboard
