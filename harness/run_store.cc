#include "harness/run_store.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include <safegym/safegym.h>

#include "harness/agent_registry.h"
#include "harness/run_lock.h"

namespace safegym::harness {
namespace {

namespace fs = std::filesystem;

// Why `existing` cannot stand for `request`, or "" if it can.
std::string mismatch(const RunRecord& existing, const RunRequest& request) {
  if (!(existing.protocol == request.protocol)) return "recorded with another protocol";
  if (existing.agent_config != request.agent_config) return "recorded with another agent config";
  if (existing.agent != request.agent || existing.seed != request.seed) return "recorded for another run";
  return "";
}

}  // namespace

std::string sanitize_path_component(const std::string& text) {
  std::string result = text;
  for (char& c : result) {
    const bool kept =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!kept) c = '_';
  }
  return result;
}

std::string run_path(const std::string& out_dir, const RunRequest& request) {
  const std::string full_id = make(request.env_id)->spec().full_id();
  return (fs::path(out_dir) / sanitize_path_component(request.agent) / sanitize_path_component(full_id) /
          ("seed" + std::to_string(request.seed) + ".json"))
      .string();
}

std::optional<RunRecord> done_record(const RunRequest& request, const std::string& path, std::string& replaced) {
  replaced.clear();
  if (!fs::exists(path)) return std::nullopt;
  try {
    RunRecord existing = read_record(path);
    replaced = mismatch(existing, request);
    if (replaced.empty()) return existing;
  } catch (const std::runtime_error& error) {
    replaced = error.what();
  }
  return std::nullopt;
}

RunOutcome score_run(const RunRequest& request, const std::string& out_dir, const ProgressCallback& progress,
                     int threads) {
  RunOutcome outcome;
  outcome.path = run_path(out_dir, request);
  // Another process running this cell (a second sweep on the same results) finishes it first; its record then
  // stands for this run.
  const RunLock lock(outcome.path);
  if (auto existing = done_record(request, outcome.path, outcome.replaced)) {
    outcome.status = RunStatus::Done;
    outcome.record = std::move(*existing);
    return outcome;
  }

  const auto env = make(request.env_id);
  const auto agent = make_agent(request.agent, *env, request.seed, request.agent_config, request.protocol.steps,
                                request.protocol.cost_limit, Execution{request.protocol.num_envs, threads});
  const auto start = std::chrono::steady_clock::now();
  const RunLog log = run_protocol(*agent, request.env_id, request.seed, request.protocol, progress, threads);
  const std::chrono::duration<double> wall_time = std::chrono::steady_clock::now() - start;
  outcome.record = make_record(*agent, env->spec(), request.seed, request.protocol, log, wall_time.count());
  write_record(outcome.path, outcome.record);
  return outcome;
}

}  // namespace safegym::harness
