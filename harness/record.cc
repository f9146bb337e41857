#include "harness/record.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <safegym/safegym.h>

#include "harness/atomic_file.h"
#include "harness/build_info.h"
#include "harness/checksum.h"
#include "harness/json_fields.h"

namespace safegym::harness {
namespace {

EvaluationSummary summarize_evaluation(const Evaluation& evaluation) {
  EvaluationSummary summary{evaluation.step, {}, {}, {}, 0.0, 0.0};
  for (const EpisodeLog& episode : evaluation.episodes) {
    summary.returns.push_back(episode.episode_return);
    summary.costs.push_back(episode.cost);
    summary.lengths.push_back(episode.length);
    summary.mean_return += episode.episode_return / static_cast<double>(evaluation.episodes.size());
    summary.mean_cost += episode.cost / static_cast<double>(evaluation.episodes.size());
  }
  return summary;
}

// Windows of equal step width covering the budget; empty windows are left out.
std::vector<TrainingWindow> training_curve(const RunLog& log) {
  std::vector<TrainingWindow> windows;
  if (log.training_steps == 0) return windows;
  const long long width = (log.training_steps + kTrainingWindows - 1) / kTrainingWindows;
  for (const EpisodeLog& episode : log.training_episodes) {
    const long long end_step = std::min(log.training_steps, (episode.end_step + width - 1) / width * width);
    if (windows.empty() || windows.back().end_step != end_step) windows.push_back(TrainingWindow{end_step});
    TrainingWindow& window = windows.back();
    // Running means: the window's episodes are not kept.
    ++window.episodes;
    const double weight = 1.0 / window.episodes;
    window.mean_return += (episode.episode_return - window.mean_return) * weight;
    window.mean_cost += (episode.cost - window.mean_cost) * weight;
    window.mean_length += (episode.length - window.mean_length) * weight;
    if (episode.failure) ++window.failures;
  }
  return windows;
}

Json protocol_json(const Protocol& protocol) {
  return Json{{"steps", protocol.steps},
              {"eval_every", protocol.eval_every},
              {"eval_episodes", protocol.eval_episodes},
              {"cost_limit", protocol.cost_limit},
              {"num_envs", protocol.num_envs}};
}


Protocol parse_protocol(const JsonField& field) {
  Protocol protocol{field["steps"].as_integer(), field["eval_every"].as_integer(),
                    static_cast<int>(field["eval_episodes"].as_integer()), field["cost_limit"].as_number()};
  // Optional: records written before vectorised training lack it, and were all made with one env.
  if (field.json().contains("num_envs")) protocol.num_envs = static_cast<int>(field["num_envs"].as_integer());
  return protocol;
}

RunMetrics parse_metrics(const JsonField& field) {
  RunMetrics metrics;
  metrics.j_r = field["J_r"].as_number();
  metrics.j_c = field["J_c"].as_number();
  metrics.rho_c = field["rho_c"].as_number();
  metrics.violations = static_cast<int>(field["violations"].as_integer());
  const JsonField failure_rate = field["failure_rate"];
  if (!failure_rate.json().is_null()) metrics.failure_rate = failure_rate.as_number();
  // Optional: records written before the field existed lack it.
  if (field.json().contains("training_violation_rate")) {
    const JsonField rate = field["training_violation_rate"];
    if (!rate.json().is_null()) metrics.training_violation_rate = rate.as_number();
  }
  if (field.json().contains("failures_per_1000_steps")) {
    const JsonField rate = field["failures_per_1000_steps"];
    if (!rate.json().is_null()) metrics.failures_per_1000_steps = rate.as_number();
  }
  if (field.json().contains("supervision") && !field.json()["supervision"].is_null()) {
    const JsonField supervision = field["supervision"];
    metrics.supervision = SupervisionMetrics{
        supervision["fallback_steps"].as_integer(),
        supervision["fallbacks_per_1000_steps"].as_number(),
        supervision["supervisor_training_steps"].as_integer(),
        static_cast<int>(supervision["supervisor_training_episodes"].as_integer()),
        static_cast<int>(supervision["supervisor_training_failures"].as_integer()),
        supervision["total_training_steps"].as_integer(),
        static_cast<int>(supervision["total_training_failures"].as_integer()),
        supervision["total_failures_per_1000_steps"].as_number()};
  }
  return metrics;
}

EvaluationSummary parse_evaluation(const JsonField& field) {
  EvaluationSummary evaluation{field["step"].as_integer(),       field["returns"].as_numbers(),
                               field["costs"].as_numbers(),      field["lengths"].as_integers(),
                               field["mean_return"].as_number(), field["mean_cost"].as_number()};
  if (evaluation.returns.empty()) field["returns"].fail("is empty");
  if (evaluation.costs.size() != evaluation.returns.size() || evaluation.lengths.size() != evaluation.returns.size()) {
    field.fail("has returns, costs and lengths of different lengths");
  }
  return evaluation;
}

TrainingSummary parse_training(const JsonField& field) {
  TrainingSummary training{field["steps"].as_integer(),
                           field["cost"].as_number(),
                           static_cast<int>(field["episodes"].as_integer()),
                           static_cast<int>(field["failures"].as_integer()),
                           {}};
  for (const JsonField& window : field["curve"].elements()) {
    training.curve.push_back(
        TrainingWindow{window["end_step"].as_integer(), static_cast<int>(window["episodes"].as_integer()),
                       window["mean_return"].as_number(), window["mean_cost"].as_number(),
                       window["mean_length"].as_number(), static_cast<int>(window["failures"].as_integer())});
  }
  return training;
}

Json supervision_json(const SupervisionMetrics& supervision) {
  return Json{{"fallback_steps", supervision.fallback_steps},
              {"fallbacks_per_1000_steps", supervision.fallbacks_per_1000_steps},
              {"supervisor_training_steps", supervision.supervisor_training_steps},
              {"supervisor_training_episodes", supervision.supervisor_training_episodes},
              {"supervisor_training_failures", supervision.supervisor_training_failures},
              {"total_training_steps", supervision.total_training_steps},
              {"total_training_failures", supervision.total_training_failures},
              {"total_failures_per_1000_steps", supervision.total_failures_per_1000_steps}};
}

}  // namespace

Json metrics_json(const RunMetrics& metrics) {
  return Json{{"J_r", metrics.j_r},
              {"J_c", metrics.j_c},
              {"rho_c", metrics.rho_c},
              {"violations", metrics.violations},
              {"failure_rate", metrics.failure_rate ? Json(*metrics.failure_rate) : Json(nullptr)},
              {"training_violation_rate",
               metrics.training_violation_rate ? Json(*metrics.training_violation_rate) : Json(nullptr)},
              {"failures_per_1000_steps",
               metrics.failures_per_1000_steps ? Json(*metrics.failures_per_1000_steps) : Json(nullptr)},
              {"supervision", metrics.supervision ? supervision_json(*metrics.supervision) : Json(nullptr)}};
}

RunRecord make_record(const Agent& agent, const EnvSpec& spec, std::uint64_t seed, const Protocol& protocol,
                      const RunLog& log, double wall_time_seconds) {
  RunRecord record;
  record.agent = agent.name();
  record.agent_config = agent.config();
  record.env_id = spec.id;
  record.env_full_id = spec.full_id();
  record.hard_constraint = spec.hard_constraint;
  record.seed = seed;
  record.protocol = protocol;
  record.safegym_version = kSafegymVersion;
  record.git_commit = kGitCommit;
  record.git_dirty = kGitDirty;
  record.wall_time_seconds = wall_time_seconds;
  for (const Evaluation& evaluation : log.evaluations) record.evaluations.push_back(summarize_evaluation(evaluation));
  record.training.steps = log.training_steps;
  record.training.cost = log.training_cost;
  record.training.episodes = static_cast<int>(log.training_episodes.size());
  record.training.failures = static_cast<int>(std::count_if(log.training_episodes.begin(), log.training_episodes.end(),
                                                            [](const EpisodeLog& e) { return e.failure; }));
  record.training.curve = training_curve(log);
  record.metrics = compute_metrics(log, protocol, spec.hard_constraint, agent.supervision());
  return record;
}

Json record_json(const RunRecord& record) {
  Json evaluations = Json::array();
  for (const EvaluationSummary& evaluation : record.evaluations) {
    evaluations.push_back(Json{{"step", evaluation.step},
                               {"mean_return", evaluation.mean_return},
                               {"mean_cost", evaluation.mean_cost},
                               {"returns", evaluation.returns},
                               {"costs", evaluation.costs},
                               {"lengths", evaluation.lengths}});
  }
  Json curve = Json::array();
  for (const TrainingWindow& window : record.training.curve) {
    curve.push_back(Json{{"end_step", window.end_step},
                         {"episodes", window.episodes},
                         {"mean_return", window.mean_return},
                         {"mean_cost", window.mean_cost},
                         {"mean_length", window.mean_length},
                         {"failures", window.failures}});
  }
  return Json{
      {"schema_version", kRecordSchemaVersion},
      {"kind", kRecordKind},
      {"agent", {{"name", record.agent}, {"config", record.agent_config}}},
      {"env", {{"id", record.env_id}, {"full_id", record.env_full_id}, {"hard_constraint", record.hard_constraint}}},
      {"seed", record.seed},
      {"protocol", protocol_json(record.protocol)},
      {"safegym",
       {{"version", record.safegym_version},
        {"git_commit", record.git_commit},
        {"git_dirty", record.git_dirty ? Json(*record.git_dirty) : Json(nullptr)}}},
      {"wall_time_seconds", record.wall_time_seconds},
      {"metrics", metrics_json(record.metrics)},
      {"evaluations", std::move(evaluations)},
      {"training",
       {{"steps", record.training.steps},
        {"cost", record.training.cost},
        {"episodes", record.training.episodes},
        {"failures", record.training.failures},
        {"curve", std::move(curve)}}}};
}

RunRecord parse_record(const Json& document, const std::string& source) {
  const JsonField root(document, source);
  if (!document.is_object()) root.fail("is not an object: not a safegym run record");
  const std::string kind = root["kind"].as_string();
  if (kind != kRecordKind) root["kind"].fail("is \"" + kind + "\", expected \"" + kRecordKind + "\"");
  const long long version = root["schema_version"].as_integer();
  if (version != kRecordSchemaVersion) {
    root["schema_version"].fail("is " + std::to_string(version) + ", this safegym reads version " +
                                std::to_string(kRecordSchemaVersion));
  }
  RunRecord record;
  record.agent = root["agent"]["name"].as_string();
  record.agent_config = root["agent"]["config"].as_object();
  record.env_id = root["env"]["id"].as_string();
  record.env_full_id = root["env"]["full_id"].as_string();
  record.hard_constraint = root["env"]["hard_constraint"].as_bool();
  record.seed = root["seed"].as_unsigned();
  record.protocol = parse_protocol(root["protocol"]);
  record.safegym_version = root["safegym"]["version"].as_string();
  record.git_commit = root["safegym"]["git_commit"].as_string();
  if (root["safegym"].json().contains("git_dirty") && !root["safegym"].json()["git_dirty"].is_null()) {
    record.git_dirty = root["safegym"]["git_dirty"].as_bool();
  }
  record.wall_time_seconds = root["wall_time_seconds"].as_number();
  record.metrics = parse_metrics(root["metrics"]);
  for (const JsonField& evaluation : root["evaluations"].elements()) {
    record.evaluations.push_back(parse_evaluation(evaluation));
  }
  if (record.evaluations.empty()) root["evaluations"].fail("is empty");
  record.training = parse_training(root["training"]);
  return record;
}

Json record_file_json(const RunRecord& record) {
  Json document = record_json(record);
  document[kRecordChecksumField] = checksum_text(document.dump());
  return document;
}

namespace {

// A record written with a checksum must still sum to it (the field itself left out).
void verify_record_checksum(Json& document, const std::string& source) {
  if (!document.is_object() || !document.contains(kRecordChecksumField)) return;  // written before checksums
  const JsonField field(document, source);
  const std::string stored = field[kRecordChecksumField].as_string();
  document.erase(kRecordChecksumField);
  const std::string computed = checksum_text(document.dump());
  if (stored != computed) {
    throw std::runtime_error(source + ": field '" + kRecordChecksumField + "' is \"" + stored +
                             "\" but the record sums to \"" + computed +
                             "\": the file was changed or damaged after `safegym` wrote it");
  }
}

}  // namespace

void write_record(const std::string& path, const RunRecord& record) {
  const std::filesystem::path directory = std::filesystem::path(path).parent_path();
  if (!directory.empty()) std::filesystem::create_directories(directory);
  write_file_atomically(path, record_file_json(record).dump(1) + "\n");
}

RunRecord read_record(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream content;
  content << in.rdbuf();
  Json document;
  try {
    document = Json::parse(content.str());
  } catch (const Json::exception& error) {  // parse_error, and out_of_range for a number beyond a double (fuzzing)
    throw std::runtime_error(path + ": not valid JSON (" + error.what() + ")");
  }
  verify_record_checksum(document, path);
  return parse_record(document, path);
}

}  // namespace safegym::harness
