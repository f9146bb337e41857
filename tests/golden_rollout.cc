#include "golden_rollout.h"

#include <cstddef>
#include <iomanip>
#include <istream>
#include <ostream>
#include <span>
#include <stdexcept>

#include <safegym/safegym.h>

namespace safegym::golden {
namespace {

// 64-bit FNV-1a over the raw bytes fed to it (doubles in the machine's byte order).
class Fnv1a {
 public:
  void add_bytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * kPrime;
  }
  void add(std::span<const double> values) { add_bytes(values.data(), values.size_bytes()); }
  void add(double value) { add_bytes(&value, sizeof value); }
  void add(bool flag) {
    const unsigned char byte = flag ? 1 : 0;
    add_bytes(&byte, 1);
  }
  std::uint64_t value() const { return hash_; }

 private:
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

void add_reset(Fnv1a& hash, const Reset& reset) {
  hash.add(reset.obs);
  hash.add_bytes(reset.obs_bytes.data(), reset.obs_bytes.size());
  hash.add(reset.info.values());
}

// Reads the header line "key value", failing with the expected key when the file does not have it.
std::string read_header_value(std::istream& in, const std::string& key) {
  std::string found_key;
  std::string value;
  if (!(in >> found_key >> value) || found_key != key) {
    throw std::runtime_error("golden file: expected header line '" + key + " <value>'");
  }
  return value;
}

}  // namespace

Trajectory record(const std::string& id, std::uint64_t seed, std::uint64_t action_seed, int steps) {
  Trajectory trajectory{id, seed, action_seed, steps, {}};
  trajectory.step_hashes.reserve(static_cast<std::size_t>(steps));
  auto env = make(id);
  Rng action_rng(action_seed);
  std::vector<double> action(flat_size(env->action_space()));

  Fnv1a hash;
  add_reset(hash, env->reset(seed));
  for (int i = 0; i < steps; ++i) {
    sample(env->action_space(), action_rng, action);
    const Step step = env->step(action);
    hash.add(step.obs);
    hash.add_bytes(step.obs_bytes.data(), step.obs_bytes.size());  // a Dict's images (none for most envs)
    hash.add(step.reward);
    hash.add(step.cost);
    hash.add(step.terminated);
    hash.add(step.truncated);
    hash.add(step.info.values());
    trajectory.step_hashes.push_back(hash.value());
    hash = Fnv1a();
    if (step.terminated || step.truncated) add_reset(hash, env->reset());
  }
  return trajectory;
}

std::filesystem::path file_path(const std::filesystem::path& dir, const std::string& id) { return dir / (id + ".txt"); }

void write(const Trajectory& trajectory, std::ostream& out) {
  out << "format " << kFormatVersion << "\n"
      << "id " << trajectory.id << "\n"
      << "seed " << trajectory.seed << "\n"
      << "action_seed " << trajectory.action_seed << "\n"
      << "steps " << trajectory.steps << "\n";
  out << std::hex << std::setfill('0');
  for (const std::uint64_t hash : trajectory.step_hashes) out << std::setw(16) << hash << "\n";
}

Trajectory read(std::istream& in) {
  const std::string format = read_header_value(in, "format");
  if (format != std::to_string(kFormatVersion)) {
    throw std::runtime_error("golden file has format " + format + ", this build writes format " +
                             std::to_string(kFormatVersion));
  }
  Trajectory trajectory;
  trajectory.id = read_header_value(in, "id");
  trajectory.seed = std::stoull(read_header_value(in, "seed"));
  trajectory.action_seed = std::stoull(read_header_value(in, "action_seed"));
  trajectory.steps = std::stoi(read_header_value(in, "steps"));
  std::uint64_t hash = 0;
  while (in >> std::hex >> hash) trajectory.step_hashes.push_back(hash);
  if (!in.eof()) throw std::runtime_error("golden file: a step hash is not a hex number");
  if (trajectory.step_hashes.size() != static_cast<std::size_t>(trajectory.steps)) {
    throw std::runtime_error("golden file: header says " + std::to_string(trajectory.steps) + " steps but it has " +
                             std::to_string(trajectory.step_hashes.size()) + " hashes");
  }
  return trajectory;
}

}  // namespace safegym::golden
