#include "leaderboard/published.h"

#include <algorithm>
#include <filesystem>

#include "harness/json_fields.h"

namespace safegym::leaderboard {
namespace {

using harness::Json;
using harness::JsonField;
using harness::read_json_file;
namespace fs = std::filesystem;

// The member `name` of `object` if it is there, or "" (a text field that may be left out).
std::string optional_text(const JsonField& object, const std::string& name) {
  return object.json().contains(name) ? object[name].as_string() : "";
}

PublishedValue read_value(const JsonField& field) {
  PublishedValue value{field["mean"].as_number(), std::nullopt};
  if (field.json().contains("std")) value.std = field["std"].as_number();
  return value;
}

PublishedRow read_row(const JsonField& field) {
  PublishedRow row;
  row.agent = field["agent"].as_string();
  row.label = field.json().contains("label") ? field["label"].as_string() : row.agent;
  if (field.json().contains("runs")) row.runs = field["runs"].as_integer();
  if (field.json().contains("metrics")) {
    const JsonField metrics = field["metrics"];
    for (const auto& [name, value] : metrics.as_object().items()) {
      const bool known = std::find(kPublishedMetricNames.begin(), kPublishedMetricNames.end(), name) !=
                         kPublishedMetricNames.end();
      if (!known) {
        metrics[name].fail("is not a metric; expected one of j_r, j_c, rho_c, violations, failure_rate, "
                           "training_violation_rate");
      }
      row.metrics.emplace(name, read_value(metrics[name]));
    }
  }
  row.finding = optional_text(field, "finding");
  return row;
}

PublishedComparison read_comparison(const std::string& path) {
  const Json document = read_json_file(path);
  const JsonField root(document, path);
  if (!document.is_object()) root.fail("is not an object: not a safegym published-results file");
  const std::string kind = root["kind"].as_string();
  if (kind != kPublishedKind) root["kind"].fail("is \"" + kind + "\", expected \"" + kPublishedKind + "\"");
  if (root["schema_version"].as_integer() != kPublishedSchemaVersion) {
    root["schema_version"].fail("is not " + std::to_string(kPublishedSchemaVersion));
  }
  PublishedComparison comparison{path, root["env"].as_string(), root["cost_limit"].as_number(),
                                 root["source"].as_string(), optional_text(root, "finding"), {}};
  for (const JsonField& row : root["rows"].elements()) comparison.rows.push_back(read_row(row));
  if (comparison.rows.empty()) root["rows"].fail("is empty, expected at least one row");
  return comparison;
}

}  // namespace

std::vector<PublishedComparison> read_published(const std::string& directory) {
  std::vector<PublishedComparison> comparisons;
  if (!fs::is_directory(directory)) return comparisons;
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  for (const fs::path& path : paths) comparisons.push_back(read_comparison(path.string()));
  return comparisons;
}

}  // namespace safegym::leaderboard
