// Golden trajectories: a short deterministic rollout of a registered env reduced to one 64-bit hash per step.
// Shared by tests/test_golden.cc, which compares the rollouts with tests/golden/, and tests/golden_tool.cc,
// which rewrites tests/golden/ (through scripts/regen_golden.sh) when behaviour changes on purpose.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace safegym::golden {

// Bump when the rollout or the hashed bytes change, so every old file is reported as out of date.
inline constexpr int kFormatVersion = 1;

inline constexpr std::uint64_t kDefaultSeed = 20261214;
inline constexpr std::uint64_t kDefaultActionSeed = 7;
inline constexpr int kDefaultSteps = 300;

struct Trajectory {
  std::string id;
  std::uint64_t seed = kDefaultSeed;                // the env's reset(seed) before the first episode
  std::uint64_t action_seed = kDefaultActionSeed;   // seeds the Rng that samples the actions
  int steps = kDefaultSteps;
  std::vector<std::uint64_t> step_hashes;           // one per step, in order
};

// Roll the env `id` (default parameters): reset(seed), then `steps` steps with actions sampled uniformly from
// the action space by Rng(action_seed), calling reset() whenever an episode ends. The hash of a step is the
// 64-bit FNV-1a of the bytes of its obs, its image parts (a Dict observation's uint8 values), reward, cost, terminated, truncated and info values; the first step
// of an episode also covers the obs and info of the reset that started it.
Trajectory record(const std::string& id, std::uint64_t seed = kDefaultSeed,
                  std::uint64_t action_seed = kDefaultActionSeed, int steps = kDefaultSteps);

// tests/golden/<id>.txt within `dir`.
std::filesystem::path file_path(const std::filesystem::path& dir, const std::string& id);

// The text format: a header of "key value" lines (format, id, seed, action_seed, steps), then one 16-digit
// hex hash per step. read() throws std::runtime_error naming what is malformed, also for a file of another
// format version.
void write(const Trajectory& trajectory, std::ostream& out);
Trajectory read(std::istream& in);

}  // namespace safegym::golden
