// Where runs are stored and how a sweep resumes: `<out>/<agent>/<env full_id, sanitized>/seed<N>.json`, one
// record per run; a run whose record exists with the same protocol and agent config is not run again.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "harness/record.h"
#include "harness/run_loop.h"

namespace safegym::harness {

// One cell of a sweep: which agent (and its config) on which env, with which seed and protocol.
struct RunRequest {
  std::string agent;
  Json agent_config = Json::object();
  std::string env_id;  // as given; may carry parameters
  std::uint64_t seed = 0;
  Protocol protocol;
};

// Characters other than [A-Za-z0-9._-] become '_': "SafetyHovership-v0(task=none)" -> "SafetyHovership-v0_task_none_".
std::string sanitize_path_component(const std::string& text);
// `<out>/<agent>/<sanitized env full_id>/seed<N>.json` (builds the env to learn its full id).
std::string run_path(const std::string& out_dir, const RunRequest& request);

// The record at `path` if it is done for `request` (same agent, config, seed and protocol). Otherwise none, and
// `replaced` says why an existing file cannot stand for the run ("" if there is no file).
std::optional<RunRecord> done_record(const RunRequest& request, const std::string& path, std::string& replaced);

enum class RunStatus {
  Done,  // done_record() found the record; nothing was run
  Ran,
};

struct RunOutcome {
  std::string path;
  RunStatus status = RunStatus::Ran;
  std::string replaced;  // why an existing record was rerun (see done_record)
  RunRecord record;
};

// Run the request unless its record is done, and write the record atomically (creating directories). Holds the
// run's lock (harness/run_lock.h) meanwhile: if another process is running the same cell, waits for it and then
// takes its record. `threads`
// steps the envs and runs the agent's updates; the record does not depend on it.
RunOutcome score_run(const RunRequest& request, const std::string& out_dir, const ProgressCallback& progress = {},
                     int threads = 1);

}  // namespace safegym::harness
