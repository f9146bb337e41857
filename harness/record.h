// Result records: one JSON file per run (agent, env, seed, protocol, build, evaluation curve, training summary,
// final metrics). The schema is versioned and documented field by field in docs/results.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "harness/agent.h"
#include "harness/metrics.h"
#include "harness/run_loop.h"

namespace safegym::harness {

inline constexpr int kRecordSchemaVersion = 1;
// write_record adds this field: checksum_text (harness/checksum.h) of the compact JSON of everything else, checked
// by read_record. Records written before it existed have none and are read as they are.
inline constexpr const char* kRecordChecksumField = "checksum";
inline constexpr const char* kRecordKind = "safegym-run";
// The training curve keeps at most this many windows of equal step width, whatever the budget.
inline constexpr int kTrainingWindows = 100;

struct EvaluationSummary {
  long long step = 0;
  std::vector<double> returns;  // one per episode, in evaluation-seed order
  std::vector<double> costs;
  std::vector<int> lengths;
  double mean_return = 0.0;
  double mean_cost = 0.0;
};

// The training episodes that ended in (end_step - width, end_step].
struct TrainingWindow {
  long long end_step = 0;
  int episodes = 0;
  double mean_return = 0.0;
  double mean_cost = 0.0;
  double mean_length = 0.0;
  int failures = 0;
};

struct TrainingSummary {
  long long steps = 0;
  double cost = 0.0;
  int episodes = 0;  // finished ones
  int failures = 0;
  std::vector<TrainingWindow> curve;
};

struct RunRecord {
  std::string agent;
  Json agent_config = Json::object();
  std::string env_id;       // registered id
  std::string env_full_id;  // with every non-default parameter
  bool hard_constraint = false;
  std::uint64_t seed = 0;
  Protocol protocol;
  std::string safegym_version;
  std::string git_commit;
  // The build's tree had modified tracked files (or git could not tell). Records written before the field existed
  // lack it; they read as unknown.
  std::optional<bool> git_dirty;
  double wall_time_seconds = 0.0;
  std::vector<EvaluationSummary> evaluations;
  TrainingSummary training;
  RunMetrics metrics;
};

// The record of a finished run; version and commit are this build's.
RunRecord make_record(const Agent& agent, const EnvSpec& spec, std::uint64_t seed, const Protocol& protocol,
                      const RunLog& log, double wall_time_seconds);

Json record_json(const RunRecord& record);
// The record as write_record writes it: record_json and its checksum.
Json record_file_json(const RunRecord& record);
// A record's "metrics" object (docs/results.md), also what the commands' --json summaries show.
Json metrics_json(const RunMetrics& metrics);
// Throws std::runtime_error "<source>: field 'a.b' ..." for a missing field, a wrong type, another schema version
// or a document that is not a safegym run record.
RunRecord parse_record(const Json& document, const std::string& source);

void write_record(const std::string& path, const RunRecord& record);  // atomically, with its checksum
// Also throws, naming the file, when the record has a checksum the content does not sum to.
RunRecord read_record(const std::string& path);

}  // namespace safegym::harness
