// `safegym sweep --agents A,B --envs X,Y [--seeds 0-4] [--jobs N] [protocol flags] [--out DIR]`: score the grid of
// (agent, env, seed) runs, skipping runs whose record is done, then build the leaderboard of the results directory.
// Locally, N worker processes each run `safegym score` for one cell. Under `mpirun -n N`, rank r runs cells
// i with i % N == r in-process, every rank writes into the shared results directory, and rank 0 builds the
// leaderboard once all ranks are done.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/mpi_world.h"
#include "apps/protocol_options.h"
#include "apps/seed_list.h"
#include "apps/text_format.h"
#include "harness/agent_registry.h"
#include "harness/run_lock.h"
#include "harness/run_store.h"

extern char** environ;

namespace safegym::cli {
namespace {

struct SweepOptions {
  std::string agents;
  std::string envs;
  ProtocolOptions protocol;
  int jobs = 1;
  std::string leaderboard_out;  // default: <out>/leaderboard
  std::string reference_dir = default_data_dir("reference");
};

struct Cell {
  std::string agent;
  std::string env;
  std::uint64_t seed = 0;
};

// Split on the commas that are not inside parentheses: env ids carry parameters, "Env-v0(a=1,b=2)".
std::vector<std::string> split_list(const std::string& text, const std::string& flag) {
  std::vector<std::string> items(1);
  int depth = 0;
  for (const char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      items.emplace_back();
    } else {
      items.back() += c;
    }
  }
  for (const std::string& item : items) {
    if (item.empty()) throw UsageError(flag + ": empty item in '" + text + "'");
  }
  return items;
}

std::vector<Cell> grid(const SweepOptions& options) {
  const auto agents = split_list(options.agents, "--agents");
  const auto known = harness::agent_names();
  for (const std::string& agent : agents) {
    if (std::find(known.begin(), known.end(), agent) == known.end()) {
      throw UsageError("--agents: unknown agent '" + agent + "' (registered: " + join(known, ", ") + ")");
    }
  }
  const auto seeds = parse_seed_list(options.protocol.seeds);
  std::vector<Cell> cells;
  for (const std::string& agent : agents) {
    for (const std::string& env : split_list(options.envs, "--envs")) {
      for (const std::uint64_t seed : seeds) cells.push_back(Cell{agent, env, seed});
    }
  }
  return cells;
}

std::string cell_name(const Cell& cell) {
  return cell.agent + " on " + cell.env + " seed " + std::to_string(cell.seed);
}

harness::RunRequest request_for(const Cell& cell, const SweepOptions& options) {
  return harness::RunRequest{cell.agent, parsed_agent_config(options.protocol), cell.env, cell.seed,
                             resolve_protocol(options.protocol, cell.env)};
}

// One whole line on stderr in one write, so the lines of ranks sharing the terminal do not interleave (std::cerr
// is unit-buffered: each << would be a write of its own).
void print_rank_line(int rank, const std::string& text) {
  const std::string line = "rank " + std::to_string(rank) + ": " + text + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
}

// Under MPI: this rank's cells, one after the other, in this process. Returns the number of failed runs.
int run_in_process(const std::vector<Cell>& cells, const SweepOptions& options, int rank) {
  int failures = 0;
  for (const Cell& cell : cells) {
    try {
      const harness::RunOutcome outcome = harness::score_run(request_for(cell, options), options.protocol.out, {},
                                                                       options.protocol.threads);
      print_rank_line(rank, outcome.status == harness::RunStatus::Done
                                ? "skipping " + outcome.path + " (done)"
                                : "wrote " + outcome.path + " (" +
                                      format_fixed(outcome.record.wall_time_seconds, 2) + " s)");
    } catch (const std::exception& error) {
      print_rank_line(rank, cell_name(cell) + " failed: " + error.what());
      ++failures;
    }
  }
  return failures;
}

pid_t spawn_worker(const Cell& cell, const SweepOptions& options) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<std::string> arguments{
      "safegym", "score", "--agent", cell.agent, "--env", cell.env, "--seeds", std::to_string(cell.seed), "--quiet"};
  for (const std::string& argument : protocol_arguments(options.protocol)) arguments.push_back(argument);
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int error = posix_spawn(&pid, self.c_str(), nullptr, nullptr, argv.data(), environ); error != 0) {
    throw std::runtime_error("cannot start a worker for " + cell_name(cell) + ": " + std::strerror(error));
  }
  return pid;
}

// Locally: the cells not done yet, `jobs` worker processes at a time. Returns the number of failed runs.
int run_local_jobs(const std::vector<Cell>& cells, const SweepOptions& options) {
  std::vector<Cell> pending;
  for (const Cell& cell : cells) {
    const harness::RunRequest request = request_for(cell, options);
    const std::string path = harness::run_path(options.protocol.out, request);
    std::string replaced;
    if (harness::done_record(request, path, replaced)) {
      std::cerr << "skipping " << path << " (done)\n";
    } else {
      pending.push_back(cell);
    }
  }
  std::map<pid_t, Cell> running;
  std::size_t next = 0;
  int failures = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < options.jobs) {
      // Cells another process (a second sweep on these results) is running go last: by then they are done, and
      // the worker that waits for its lock finds the record.
      const auto free = std::find_if(pending.begin() + static_cast<std::ptrdiff_t>(next), pending.end(),
                                     [&](const Cell& cell) {
                                       return !harness::run_locked_elsewhere(
                                           harness::run_path(options.protocol.out, request_for(cell, options)));
                                     });
      if (free != pending.end()) std::rotate(pending.begin() + static_cast<std::ptrdiff_t>(next), free, free + 1);
      running.emplace(spawn_worker(pending[next], options), pending[next]);
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waiting for workers: ") + std::strerror(errno));
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::cerr << cell_name(found->second) << " failed ("
                << (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                      : "signal " + std::to_string(WTERMSIG(status)))
                << ")\n";
      ++failures;
    }
    running.erase(found);
  }
  return failures;
}

void run(const SweepOptions& options) {
  const MpiWorld world;
  const std::vector<Cell> cells = grid(options);
  parsed_agent_config(options.protocol);  // a bad --agent-config is a usage error, before any run
  if (world.launched_by_mpi() && options.jobs != 1) {
    throw UsageError("--jobs is for local sweeps; under mpirun the ranks are the workers (mpirun -n N)");
  }
  std::vector<Cell> mine;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(world.size())) == world.rank()) mine.push_back(cells[i]);
  }
  const int failures =
      world.launched_by_mpi() ? run_in_process(mine, options, world.rank()) : run_local_jobs(mine, options);
  const int total_failures = world.barrier_sum(failures);
  // With every run failed there may be no results directory, hence no leaderboard to build.
  if (world.rank() == 0 && std::filesystem::is_directory(options.protocol.out)) {
    build_leaderboard_files(options.protocol.out, options.leaderboard_out, options.reference_dir, false);
  }
  if (total_failures > 0) {
    throw std::runtime_error(std::to_string(total_failures) + " of " + std::to_string(cells.size()) +
                             " runs failed (see above); rerun the same command to retry them");
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto* command = app.add_subcommand("sweep",
                                     "Score a grid of agents x envs x seeds in parallel processes (or MPI "
                                     "ranks under mpirun), skipping finished runs; then build the leaderboard.");
  auto options = std::make_shared<SweepOptions>();
  command->add_option("--agents", options->agents, "Agents, comma-separated")->required();
  command->add_option("--envs", options->envs, "Env ids, comma-separated (commas inside parameters are kept)")
      ->required();
  add_protocol_options(*command, options->protocol);
  command->add_option("--jobs", options->jobs, "Local worker processes (not under mpirun)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  command->add_option("--leaderboard-out", options->leaderboard_out,
                      "Where the leaderboard goes (default: <out>/leaderboard)");
  command->add_option("--reference", options->reference_dir, "Directory of reference results for normalisation")
      ->capture_default_str();
  command->callback([options] { run(*options); });
}

}  // namespace safegym::cli
