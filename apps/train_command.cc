// `safegym train ALGO ENV [--seed S] [--steps N] [--config FILE] [--set k=v ...] [--out DIR] [--checkpoint-every N]
// [--resume] [--eval-every E] [--eval-episodes K] [--cost-limit D] [--num-envs N] [--threads T] [--json]`: one run of the scoring protocol with a
// checkpoint (DIR/checkpoint.sgckpt) every N steps and at the end, and the run's record (DIR/record.json). --resume
// continues from the checkpoint and gives the same record as an uninterrupted run. --cost-limit replaces the env's
// cost limit in the protocol and in what the agent sees as its env's spec.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <safegym/safegym.h>

#include "apps/agent_config_flags.h"
#include "apps/commands.h"
#include "apps/progress_line.h"
#include "apps/protocol_options.h"
#include "apps/text_format.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/record.h"
#include "harness/run_store.h"
#include "harness/training_session.h"

namespace safegym::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCheckpointFile = "checkpoint.sgckpt";
constexpr const char* kRecordFile = "record.json";

struct TrainOptions {
  std::string algorithm;
  std::string env;
  std::uint64_t seed = 0;
  long long steps = kDefaultSteps;
  long long eval_every = kDefaultEvalEvery;
  int eval_episodes = kDefaultEvalEpisodes;
  std::optional<double> cost_limit;  // default: the env's spec
  std::optional<long long> checkpoint_every;  // default: eval_every
  int num_envs = 1;
  int threads = 1;
  AgentConfigFlags config;
  std::string out;  // default: runs/ALGO/ENV/seedS
  bool resume = false;
  bool json = false;
};

std::string output_dir(const TrainOptions& options) {
  if (!options.out.empty()) return options.out;
  return (fs::path("runs") / harness::sanitize_path_component(options.algorithm) /
          harness::sanitize_path_component(options.env) / ("seed" + std::to_string(options.seed)))
      .string();
}

// What differs between the run a checkpoint holds and the one the command line asks for, or "" if nothing.
std::string difference(const harness::RunIdentity& saved, const harness::RunIdentity& requested) {
  if (saved.agent != requested.agent) return "agent '" + saved.agent + "', not '" + requested.agent + "'";
  if (saved.env_id != requested.env_id) return "env " + saved.env_id + ", not " + requested.env_id;
  if (saved.seed != requested.seed) {
    return "seed " + std::to_string(saved.seed) + ", not " + std::to_string(requested.seed);
  }
  if (saved.agent_config != requested.agent_config) {
    return "agent config " + saved.agent_config.dump() + ", not " + requested.agent_config.dump();
  }
  const harness::Protocol& a = saved.protocol;
  const harness::Protocol& b = requested.protocol;
  if (a.steps != b.steps) return "--steps " + std::to_string(a.steps) + ", not " + std::to_string(b.steps);
  if (a.eval_every != b.eval_every) {
    return "--eval-every " + std::to_string(a.eval_every) + ", not " + std::to_string(b.eval_every);
  }
  if (a.eval_episodes != b.eval_episodes) {
    return "--eval-episodes " + std::to_string(a.eval_episodes) + ", not " + std::to_string(b.eval_episodes);
  }
  if (a.cost_limit != b.cost_limit) {
    return "cost limit " + format_number(a.cost_limit) + ", not " + format_number(b.cost_limit);
  }
  if (a.num_envs != b.num_envs) return "--num-envs " + std::to_string(a.num_envs) + ", not " + std::to_string(b.num_envs);
  return "";
}

// The agent and the state its session starts from: new, or the checkpoint's after checking it is the same run.
struct Start {
  std::unique_ptr<harness::Agent> agent;
  harness::TrainingState state;
  double wall_time_seconds = 0.0;
};

Start start_run(const TrainOptions& options, const Env& env, const harness::Protocol& protocol,
                const std::string& checkpoint_path) {
  const harness::Json config = resolve_agent_config(options.algorithm, options.config);
  Start start{harness::make_agent(options.algorithm, env, options.seed, config, protocol.steps, protocol.cost_limit,
                                  harness::Execution{protocol.num_envs, options.threads}),
              {},
              0.0};
  if (!options.resume) {
    if (fs::exists(checkpoint_path)) {
      throw UsageError("train: " + checkpoint_path +
                       " exists; pass --resume to continue that run or --out to train elsewhere");
    }
    return start;
  }
  if (!fs::exists(checkpoint_path)) throw std::runtime_error("train --resume: no checkpoint at " + checkpoint_path);
  harness::LoadedCheckpoint loaded = harness::read_checkpoint(checkpoint_path, options.threads);
  const harness::RunIdentity requested{start.agent->name(), start.agent->config(), options.env, options.seed,
                                       protocol};
  const std::string differs = difference(loaded.checkpoint.run, requested);
  if (!differs.empty()) {
    throw UsageError("train --resume: " + checkpoint_path + " holds another run (" + differs +
                     "); repeat the command that started it");
  }
  return Start{std::move(loaded.agent), std::move(loaded.checkpoint.training), loaded.checkpoint.wall_time_seconds};
}

void print_summary(std::ostream& out, const harness::RunRecord& record, const std::string& checkpoint_path,
                   const std::string& record_path) {
  const harness::RunMetrics& metrics = record.metrics;
  out << record.agent << " on " << record.env_full_id << " seed " << record.seed << ": " << record.training.steps
      << " training steps, " << record.training.episodes << " episodes, " << format_fixed(record.wall_time_seconds, 2)
      << " s";
  if (record.protocol.num_envs > 1) out << " (" << record.protocol.num_envs << " envs)";
  out << "\n";
  out << "  final evaluation (" << record.protocol.eval_episodes << " episodes): J_r "
      << format_fixed(metrics.j_r, 2) << ", J_c " << format_fixed(metrics.j_c, 2) << ", violations "
      << metrics.violations << " (cost > " << format_number(record.protocol.cost_limit) << ")\n";
  out << "  training: rho_c " << format_fixed(metrics.rho_c, 4);
  if (metrics.training_violation_rate) {
    out << ", training episodes over the limit " << format_fixed(100.0 * *metrics.training_violation_rate, 2) << "%";
  }
  if (metrics.failure_rate) out << ", failure rate " << format_fixed(*metrics.failure_rate, 3);
  if (metrics.supervision) {
    out << "\n  supervision: " << metrics.supervision->fallback_steps << " training steps overruled ("
        << format_fixed(metrics.supervision->fallbacks_per_1000_steps, 1) << " per 1000)";
    if (metrics.supervision->supervisor_training_steps > 0) {
      out << ", supervisor trained " << metrics.supervision->supervisor_training_steps << " steps with "
          << metrics.supervision->supervisor_training_failures << " failures";
    }
  }
  out << "\n  checkpoint " << checkpoint_path << "\n  record     " << record_path << "\n";
}

harness::Json summary_json(const harness::RunRecord& record, const std::string& checkpoint_path,
                           const std::string& record_path, long long resumed_from) {
  return harness::Json{
      {"agent", record.agent},
      {"env", record.env_full_id},
      {"seed", record.seed},
      {"steps", record.training.steps},
      {"resumed_from_step", resumed_from},
      {"wall_time_seconds", record.wall_time_seconds},
      {"checkpoint", checkpoint_path},
      {"record", record_path},
      {"metrics", harness::metrics_json(record.metrics)}};
}

void run_train(const TrainOptions& options) {
  const std::vector<std::string> agents = harness::agent_names();
  if (std::find(agents.begin(), agents.end(), options.algorithm) == agents.end()) {
    throw UsageError("train: unknown agent '" + options.algorithm + "' (registered: " + join(agents, ", ") + ")");
  }
  const auto env = make(options.env);
  const harness::Protocol protocol{options.steps, options.eval_every, options.eval_episodes,
                                   options.cost_limit.value_or(env->spec().cost_limit), options.num_envs};
  const long long checkpoint_every = options.checkpoint_every.value_or(options.eval_every);
  const fs::path out_dir = output_dir(options);
  const std::string checkpoint_path = (out_dir / kCheckpointFile).string();
  const std::string record_path = (out_dir / kRecordFile).string();

  Start start = start_run(options, *env, protocol, checkpoint_path);
  harness::Agent& agent = *start.agent;
  const long long resumed_from = start.state.log.training_steps;
  harness::TrainingSession session(agent, options.env, options.seed, protocol, std::move(start.state),
                                   options.threads);

  const auto began = std::chrono::steady_clock::now();
  const auto wall_time = [&] {
    return start.wall_time_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  };
  {
    ProgressLine progress(options.algorithm + " on " + options.env + " seed " + std::to_string(options.seed),
                          resumed_from);
    const auto report = [&](const harness::Progress& p) { progress.update(p); };
    // A checkpoint at every multiple of checkpoint_every and at the end (also when resuming a finished run).
    do {
      const long long next = (session.log().training_steps / checkpoint_every + 1) * checkpoint_every;
      session.run_until(next, report);
      fs::create_directories(out_dir);  // only now: a run that fails before its first checkpoint leaves nothing
      harness::write_checkpoint(checkpoint_path, harness::checkpoint_of(session, agent, wall_time()), agent);
    } while (!session.finished());
  }
  const harness::RunRecord record =
      harness::make_record(agent, env->spec(), options.seed, protocol, session.log(), wall_time());
  harness::write_record(record_path, record);
  if (options.json) {
    std::cout << summary_json(record, checkpoint_path, record_path, resumed_from).dump(2) << "\n";
  } else {
    print_summary(std::cout, record, checkpoint_path, record_path);
  }
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* command = app.add_subcommand(
      "train", "Train an agent on an env with the scoring protocol, checkpointing as it goes; write its record");
  command->add_option("algorithm", options->algorithm, "Agent name (ppo, ppo_lag, ..., or random)")->required();
  command->add_option("env", options->env, "Env id, optionally with parameters")->required();
  command->add_option("--seed", options->seed, "Run seed (agent, training and evaluation episodes)")
      ->capture_default_str();
  command->add_option("--steps", options->steps, "Training budget in env steps (0: evaluate only)")
      ->check(CLI::Range(0LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  command->add_option("--eval-every", options->eval_every, "Training steps between evaluations")
      ->check(CLI::Range(1LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  command->add_option("--eval-episodes", options->eval_episodes, "Episodes per evaluation (K)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  command->add_option("--cost-limit", options->cost_limit, "Cost limit d (default: the env's spec)")
      ->check(CLI::Range(0.0, std::numeric_limits<double>::max()));
  command->add_option("--checkpoint-every", options->checkpoint_every,
                      "Training steps between checkpoints (default: --eval-every)")
      ->check(CLI::Range(1LL, std::numeric_limits<long long>::max()));
  add_execution_options(*command, options->num_envs, options->threads);
  add_agent_config_flags(*command, options->config);
  command->add_option("--out", options->out, "Run directory (default: runs/ALGO/ENV/seedS)");
  command->add_flag("--resume", options->resume, "Continue the run in --out from its checkpoint");
  command->add_flag("--json", options->json, "Print the summary as one JSON document");
  command->callback([options] { run_train(*options); });
}

}  // namespace safegym::cli
