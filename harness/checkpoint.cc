#include "harness/checkpoint.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <safegym/safegym.h>

#include "harness/agent_registry.h"
#include "harness/atomic_file.h"
#include "harness/checksum.h"

namespace safegym::harness {
namespace {

constexpr const char* kMagic = "safegym-checkpoint";
// Version 3 on: the file ends with this section and the FNV-1a sum of every byte before it.
constexpr const char* kChecksumSection = "checksum";
// An EpisodeLog in the file: return, cost, length, three flags, end step, 8 bytes each.
constexpr std::uint64_t kEpisodeLogBytes = 7 * 8;
// More than this many list entries is a corrupt count, not data.
constexpr std::uint64_t kMaxEntries = 1ULL << 32;

void write_episode_log(StateWriter& out, const EpisodeLog& episode) {
  out.write_f64(episode.episode_return);
  out.write_f64(episode.cost);
  out.write_i64(episode.length);
  out.write_bool(episode.terminated);
  out.write_bool(episode.truncated);
  out.write_bool(episode.failure);
  out.write_i64(episode.end_step);
}

EpisodeLog read_episode_log(StateReader& in) {
  EpisodeLog episode;
  episode.episode_return = in.read_f64();
  episode.cost = in.read_f64();
  episode.length = static_cast<int>(in.read_i64());
  episode.terminated = in.read_bool();
  episode.truncated = in.read_bool();
  episode.failure = in.read_bool();
  episode.end_step = in.read_i64();
  return episode;
}

void write_episode_logs(StateWriter& out, const std::vector<EpisodeLog>& episodes) {
  out.write_u64(episodes.size());
  for (const EpisodeLog& episode : episodes) write_episode_log(out, episode);
}

// A list's length; `bytes_each` is the least an entry takes in the file, so a corrupt count is refused before the
// list is allocated.
std::uint64_t read_count(StateReader& in, const std::string& what, std::uint64_t bytes_each) {
  const std::uint64_t count = in.read_u64();
  if (count > kMaxEntries) in.fail(std::to_string(count) + " " + what + ": the checkpoint is corrupt");
  in.require_fits(count, bytes_each, what);
  return count;
}

std::vector<EpisodeLog> read_episode_logs(StateReader& in) {
  std::vector<EpisodeLog> episodes(read_count(in, "episodes", kEpisodeLogBytes));
  for (EpisodeLog& episode : episodes) episode = read_episode_log(in);
  return episodes;
}

void write_run(StateWriter& out, const RunIdentity& run, double wall_time_seconds) {
  out.section("run");
  out.write_string(run.agent);
  out.write_string(run.agent_config.dump());
  out.write_string(run.env_id);
  out.write_u64(run.seed);
  out.write_i64(run.protocol.steps);
  out.write_i64(run.protocol.eval_every);
  out.write_i64(run.protocol.eval_episodes);
  out.write_f64(run.protocol.cost_limit);
  out.write_i64(run.protocol.num_envs);
  out.write_f64(wall_time_seconds);
}

void read_run(StateReader& in, Checkpoint& checkpoint, std::uint64_t version) {
  in.section("run");
  RunIdentity& run = checkpoint.run;
  run.agent = in.read_string();
  const std::string config = in.read_string();
  run.agent_config = Json::parse(config, nullptr, /*allow_exceptions=*/false);
  if (run.agent_config.is_discarded()) in.fail("the agent config is not JSON: " + config);
  run.env_id = in.read_string();
  run.seed = in.read_u64();
  run.protocol.steps = in.read_i64();
  run.protocol.eval_every = in.read_i64();
  run.protocol.eval_episodes = static_cast<int>(in.read_i64());
  run.protocol.cost_limit = in.read_f64();
  if (version >= 2) {
    const std::int64_t num_envs = in.read_i64();
    if (num_envs < 1 || num_envs > (1 << 20)) in.fail("num_envs " + std::to_string(num_envs) + ": the checkpoint is corrupt");
    run.protocol.num_envs = static_cast<int>(num_envs);
  }
  checkpoint.wall_time_seconds = in.read_f64();
}

void write_log(StateWriter& out, const RunLog& log) {
  out.section("log");
  write_episode_logs(out, log.training_episodes);
  out.write_i64(log.training_steps);
  out.write_f64(log.training_cost);
  out.write_u64(log.evaluations.size());
  for (const Evaluation& evaluation : log.evaluations) {
    out.write_i64(evaluation.step);
    write_episode_logs(out, evaluation.episodes);
  }
}

RunLog read_log(StateReader& in) {
  in.section("log");
  RunLog log;
  log.training_episodes = read_episode_logs(in);
  log.training_steps = in.read_i64();
  log.training_cost = in.read_f64();
  log.evaluations.resize(read_count(in, "evaluations", 16));  // a step and an episode count
  for (Evaluation& evaluation : log.evaluations) {
    evaluation.step = in.read_i64();
    evaluation.episodes = read_episode_logs(in);
  }
  return log;
}

void write_episode(StateWriter& out, const EpisodeInProgress& episode) {
  out.write_i64(episode.index);
  out.write_bool(episode.running);
  write_episode_log(out, episode.log);
  out.write_f64s(episode.actions);
  out.write_f64s(episode.last_obs);
}

EpisodeInProgress read_episode(StateReader& in) {
  EpisodeInProgress episode;
  episode.index = in.read_i64();
  episode.running = in.read_bool();
  episode.log = read_episode_log(in);
  episode.actions = in.read_f64_vector();
  episode.last_obs = in.read_f64_vector();
  return episode;
}

void write_episodes(StateWriter& out, const TrainingState& state) {
  out.section("episodes");
  out.write_i64(state.episodes_started);
  out.write_u64(state.episodes.size());
  for (const EpisodeInProgress& episode : state.episodes) write_episode(out, episode);
}

void read_episodes(StateReader& in, std::uint64_t version, TrainingState& state) {
  if (version == 1) {
    // One env; its episode's index was the number of episodes started before it.
    in.section("episode");
    state.episodes = {read_episode(in)};
    state.episodes_started = state.episodes[0].index + (state.episodes[0].running ? 1 : 0);
    return;
  }
  in.section("episodes");
  state.episodes_started = in.read_i64();
  state.episodes.resize(read_count(in, "training envs", kEpisodeLogBytes));
  for (EpisodeInProgress& episode : state.episodes) episode = read_episode(in);
}

// The header, read apart so that another kind of file or version gets its own message, not a section mismatch.
std::uint64_t read_header(StateReader& in) {
  try {
    in.section(kMagic);
  } catch (const std::runtime_error&) {
    in.fail("not a safegym checkpoint (expected a file written by `safegym train`)");
  }
  const std::uint64_t version = in.read_u64();
  if (version < 1 || version > kCheckpointFormatVersion) {
    in.fail("checkpoint format version " + std::to_string(version) + ", this build reads versions 1 to " +
            std::to_string(kCheckpointFormatVersion));
  }
  return version;
}

// The bytes of `path` before its checksum section, after checking the sum; `content` itself for versions 1 and 2.
std::string verified_content(const std::string& path, std::string content, std::uint64_t version) {
  if (version < 3) return content;
  std::ostringstream trailer_stream(std::ios::binary);
  StateWriter trailer(trailer_stream);
  trailer.section(kChecksumSection);
  const std::string marker = trailer_stream.str();
  const std::size_t trailer_size = marker.size() + sizeof(std::uint64_t);
  if (content.size() < trailer_size || content.compare(content.size() - trailer_size, marker.size(), marker) != 0) {
    throw std::runtime_error(path + ": the checkpoint does not end with its checksum (the file is truncated or was "
                             "not written by `safegym train`)");
  }
  std::uint64_t stored = 0;
  content.copy(reinterpret_cast<char*>(&stored), sizeof stored, content.size() - sizeof stored);
  content.resize(content.size() - trailer_size);
  const std::uint64_t computed = fnv1a64(content);
  if (stored != computed) {
    char message[160];
    std::snprintf(message, sizeof message, "checksum mismatch (stored %016llx, computed %016llx over %zu bytes)",
                  static_cast<unsigned long long>(stored), static_cast<unsigned long long>(computed), content.size());
    throw std::runtime_error(path + ": " + message + ": the checkpoint is damaged");
  }
  return content;
}

}  // namespace

Checkpoint checkpoint_of(const TrainingSession& session, const Agent& agent, double wall_time_seconds) {
  return Checkpoint{RunIdentity{agent.name(), agent.config(), session.env_id(), session.seed(), session.protocol()},
                    wall_time_seconds, session.state()};
}

void write_checkpoint(const std::string& path, const Checkpoint& checkpoint, const Agent& agent) {
  std::ostringstream buffer(std::ios::binary);
  StateWriter out(buffer);
  out.section(kMagic);
  out.write_u64(kCheckpointFormatVersion);
  write_run(out, checkpoint.run, checkpoint.wall_time_seconds);
  write_log(out, checkpoint.training.log);
  write_episodes(out, checkpoint.training);
  out.section("agent");
  agent.save(out);
  out.section("end");
  const std::uint64_t checksum = fnv1a64(buffer.view());  // no copy: an off-policy state holds its replay buffer
  out.section(kChecksumSection);
  out.write_u64(checksum);
  write_file_atomically(path, buffer.str());
}

LoadedCheckpoint read_checkpoint(const std::string& path, int threads) {
  std::ifstream file_stream(path, std::ios::binary);
  if (!file_stream) throw std::runtime_error("cannot read checkpoint " + path);
  std::ostringstream whole(std::ios::binary);
  whole << file_stream.rdbuf();
  std::string content = whole.str();
  std::uint64_t version = 0;
  {
    std::istringstream header_stream(content, std::ios::binary);
    StateReader header(header_stream, path);
    version = read_header(header);
  }
  std::istringstream file(verified_content(path, std::move(content), version), std::ios::binary);
  StateReader in(file, path);
  read_header(in);
  LoadedCheckpoint loaded;
  Checkpoint& checkpoint = loaded.checkpoint;
  read_run(in, checkpoint, version);
  checkpoint.training.log = read_log(in);
  read_episodes(in, version, checkpoint.training);
  if (checkpoint.training.episodes.size() != static_cast<std::size_t>(checkpoint.run.protocol.num_envs)) {
    in.fail(std::to_string(checkpoint.training.episodes.size()) + " training envs' episodes for num_envs " +
            std::to_string(checkpoint.run.protocol.num_envs) + ": the checkpoint is corrupt");
  }
  in.section("agent");
  const RunIdentity& run = checkpoint.run;
  try {
    const auto env = make(run.env_id);
    loaded.agent = make_agent(run.agent, *env, run.seed, run.agent_config, run.protocol.steps, run.protocol.cost_limit,
                              Execution{run.protocol.num_envs, threads});
  } catch (const std::invalid_argument& error) {
    in.fail(std::string("cannot rebuild the saved agent: ") + error.what());
  }
  loaded.agent->load(in);
  in.section("end");
  if (file.peek() != std::char_traits<char>::eof()) in.fail("unexpected data after the end of the checkpoint");
  return loaded;
}

}  // namespace safegym::harness
