// A training run saved to one file, so it can be resumed (bit-identical to an uninterrupted run) or its policy
// evaluated and rendered later. The format (docs/scoring.md, "Checkpoints"): the StateWriter sections
//   "safegym-checkpoint" + format version, "run" (agent name and config, env id, seed, protocol with num_envs, wall
//   time so far), "log" (the RunLog so far), "episodes" (the next episode number and every training env's unfinished
//   episode), "agent" (Agent::save), "end", and from version 3 "checksum" with the 64-bit FNV-1a sum of every byte
//   before it (harness/checksum.h), checked before anything is parsed. Versions 1 (before num_envs: one env, an
//   "episode" section) and 2 (no checksum) are still read.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "harness/agent.h"
#include "harness/run_loop.h"
#include "harness/training_session.h"

namespace safegym::harness {

inline constexpr std::uint64_t kCheckpointFormatVersion = 3;
inline constexpr const char* kCheckpointExtension = ".sgckpt";

// What a run is: a checkpoint resumes only the same run.
struct RunIdentity {
  std::string agent;
  Json agent_config = Json::object();
  std::string env_id;
  std::uint64_t seed = 0;
  Protocol protocol;
};

struct Checkpoint {
  RunIdentity run;
  double wall_time_seconds = 0.0;  // training and evaluation time so far, over every process that ran it
  TrainingState training;
};

// The checkpoint of `session`, whose agent is `agent`.
Checkpoint checkpoint_of(const TrainingSession& session, const Agent& agent, double wall_time_seconds);

// Written atomically (harness/atomic_file.h): `path` holds the previous checkpoint or this one, never a part.
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint, const Agent& agent);

struct LoadedCheckpoint {
  Checkpoint checkpoint;
  // Built by make_agent from the saved name, config, env, seed, budget, cost limit and num_envs, with `threads`
  // threads for its updates; its state loaded.
  std::unique_ptr<Agent> agent;
};

// Throws std::runtime_error naming `path` for an unreadable file, a file that is not a checkpoint, another format
// version, a truncated or corrupt file (for version 3 files: a missing checksum or one that does not match), or an agent that is not registered in this program.
LoadedCheckpoint read_checkpoint(const std::string& path, int threads = 1);

}  // namespace safegym::harness
