// `safegym bench [--json] [--ids ID...] [--seconds S]`: a quick speed table of the registered envs, measured with
// the same workloads as the Google Benchmark programs in bench/ (bench/workloads.h): single-env steps/s,
// the ratio to the env's raw physics, reset time, heap per instance, and VectorEnv throughput on 1 and 2 threads
// against a plain loop. Figures are wall-clock rates; docs/performance.md explains them.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "apps/commands.h"
#include "apps/env_json.h"
#include "bench/workloads.h"

namespace safegym::cli {
namespace {

constexpr std::uint64_t kSeed = 2026;
constexpr int kRepetitions = 3;
// A vector batch should take about this long, so a step's synchronisation is small against its work.
constexpr double kTargetBatchSeconds = 1e-3;
constexpr int kMinVectorEnvs = 64;
constexpr int kMaxVectorEnvs = 4096;

struct BenchOptions {
  bool json = false;
  std::vector<std::string> ids;
  double seconds = 0.2;
};

struct EnvFigures {
  std::string id;
  double env_steps_per_second = 0;
  std::optional<double> physics_steps_per_second;  // reset time subtracted
  double reset_seconds = 0;
  double heap_bytes_per_env = 0;
  int num_envs = 0;
  double loop_steps_per_second = 0;
  double vector_1_thread = 0;
  double vector_2_threads = 0;
};

// The smallest power of two of envs whose batch takes kTargetBatchSeconds on one thread, within the limits.
int vector_size(double env_steps_per_second) {
  int num_envs = kMinVectorEnvs;
  while (num_envs < kMaxVectorEnvs && num_envs < kTargetBatchSeconds * env_steps_per_second) num_envs *= 2;
  return num_envs;
}

EnvFigures measure(const std::string& id, double seconds) {
  EnvFigures figures;
  figures.id = id;
  bench::EnvWorkload workload(id, kSeed);
  figures.env_steps_per_second = bench::median_rate([&](std::size_t n) { workload.run_env(n * 256); }, 256, seconds,
                                                    kRepetitions);
  const double resets_per_second =
      bench::median_rate([&](std::size_t n) { workload.run_resets(n * 64); }, 64, seconds, kRepetitions);
  figures.reset_seconds = 1.0 / resets_per_second;
  if (workload.has_physics()) {
    const double physics_rate =
        bench::median_rate([&](std::size_t n) { workload.run_physics(n * 256); }, 256, seconds, kRepetitions);
    const double step_seconds = 1.0 / physics_rate - workload.resets_per_step() * figures.reset_seconds;
    figures.physics_steps_per_second = 1.0 / step_seconds;
  }
  figures.heap_bytes_per_env = bench::heap_bytes_per_env(id);

  figures.num_envs = vector_size(figures.env_steps_per_second);
  bench::PlainLoopWorkload loop(id, figures.num_envs, kSeed);
  figures.loop_steps_per_second =
      bench::median_rate([&](std::size_t n) { loop.run(n); }, loop.env_steps_per_batch(), seconds, kRepetitions);
  for (const int threads : {1, 2}) {
    bench::VectorWorkload vector(id, figures.num_envs, {.num_threads = threads, .seed = kSeed});
    const double rate = bench::median_rate([&](std::size_t n) { vector.run(n); }, vector.env_steps_per_batch(),
                                           seconds, kRepetitions);
    (threads == 1 ? figures.vector_1_thread : figures.vector_2_threads) = rate;
  }
  return figures;
}

// The env step time the env spends outside its physics, as env steps/s over physics steps/s.
std::optional<double> physics_ratio(const EnvFigures& figures) {
  if (!figures.physics_steps_per_second) return std::nullopt;
  return figures.env_steps_per_second / *figures.physics_steps_per_second;
}

Json figures_json(const EnvFigures& f) {
  const auto ratio = physics_ratio(f);
  return Json{{"id", f.id},
              {"env_steps_per_second", f.env_steps_per_second},
              {"physics_steps_per_second", f.physics_steps_per_second ? Json(*f.physics_steps_per_second) : Json()},
              {"env_over_physics", ratio ? Json(*ratio) : Json()},
              {"reset_seconds", f.reset_seconds},
              {"heap_bytes_per_env", f.heap_bytes_per_env},
              {"num_envs", f.num_envs},
              {"plain_loop_steps_per_second", f.loop_steps_per_second},
              {"vector_1_thread_steps_per_second", f.vector_1_thread},
              {"vector_2_threads_steps_per_second", f.vector_2_threads},
              {"vector_1_thread_over_plain_loop", f.vector_1_thread / f.loop_steps_per_second},
              {"scaling_2_over_1_threads", f.vector_2_threads / f.vector_1_thread}};
}

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

void print_table(const std::vector<EnvFigures>& all) {
  std::cout << "| env | env steps/s | env / physics | reset (us) | heap/env (KiB) | num_envs | loop steps/s | "
               "vector 1 thr | vector 2 thr | 1 thr / loop | 2 thr / 1 thr |\n";
  std::cout << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const EnvFigures& f : all) {
    const auto ratio = physics_ratio(f);
    std::cout << "| " << f.id << " | " << fixed(f.env_steps_per_second, 0) << " | "
              << (ratio ? fixed(*ratio, 3) : "-") << " | " << fixed(f.reset_seconds * 1e6, 3) << " | "
              << fixed(f.heap_bytes_per_env / 1024, 1) << " | " << f.num_envs << " | "
              << fixed(f.loop_steps_per_second, 0) << " | " << fixed(f.vector_1_thread, 0) << " | "
              << fixed(f.vector_2_threads, 0) << " | " << fixed(f.vector_1_thread / f.loop_steps_per_second, 3)
              << " | " << fixed(f.vector_2_threads / f.vector_1_thread, 3) << " |\n";
  }
}

void run(const BenchOptions& options) {
  if (!(options.seconds > 0) || !std::isfinite(options.seconds)) {
    throw UsageError("--seconds must be a positive number of seconds");
  }
  std::vector<std::string> ids = options.ids;
  if (ids.empty()) {  // every id but the Vision ids (bench them by name: each step renders a frame)
    for (const std::string& id : list_envs()) {
      if (!registered_spec(id).image_observation) ids.push_back(id);
    }
  }
  for (const std::string& id : ids) {  // unknown ids fail before any timing
    try {
      registered_spec(id);
    } catch (const std::invalid_argument& error) {
      throw UsageError(std::string("--ids: ") + error.what());
    }
  }
  std::vector<EnvFigures> all;
  for (const std::string& id : ids) {
    all.push_back(measure(id, options.seconds));
    if (!options.json) std::cerr << "measured " << id << "\n";
  }
  if (!options.json) {
    print_table(all);
    return;
  }
  Json envs = Json::array();
  for (const EnvFigures& figures : all) envs.push_back(figures_json(figures));
  std::cout << Json{{"seconds_per_measurement", options.seconds}, {"repetitions", kRepetitions}, {"envs", envs}}.dump(2)
            << "\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "bench", "Measure env steps/s, the ratio to raw physics, and VectorEnv throughput on 1 and 2 threads.");
  auto options = std::make_shared<BenchOptions>();
  command->add_flag("--json", options->json, "Print one JSON document (fields in docs/cli.md)");
  command->add_option("--ids", options->ids, "Env ids to measure (default: every registered id but the Vision ids)");
  command->add_option("--seconds", options->seconds, "Wall time of each measurement (median of 3; default 0.2)");
  command->callback([options] { run(*options); });
}

}  // namespace safegym::cli
