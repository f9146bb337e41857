// `safegym rollout ID|--all [--agent random|zero] [--episodes N] [--seed S] [--json] [--observation-png FILE]`: play
// episodes with a trivial agent and report return, cost and length per episode. Everything but the steps-per-second figure
// is determined by the seed, and that figure is kept out of the JSON so equal seeds print equal documents.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <safegym/png_writer.h>
#include <safegym/safegym.h>

#include "apps/commands.h"
#include "apps/env_json.h"
#include "apps/text_format.h"
#include "harness/agent_registry.h"

namespace safegym::cli {
namespace {

// CLI11 reads "-1" into an unsigned option as 2^64 - 1.
const CLI::Validator kNotNegative(
    [](const std::string& text) { return text.starts_with('-') ? "expects a non-negative integer, got " + text : ""; },
    "", "NOT_NEGATIVE");

struct RolloutOptions {
  std::string id;
  bool all = false;
  std::string agent = "random";
  int episodes = 3;
  std::uint64_t seed = 0;
  bool json = false;
  std::string observation_png;  // write the first observation's image part here
};

struct EpisodeResult {
  double episode_return = 0.0;  // undiscounted
  double cost = 0.0;
  int length = 0;
  bool terminated = false;
  bool truncated = false;
};

struct Rollout {
  std::string id;
  std::string full_id;
  std::vector<EpisodeResult> episodes;
  double steps_per_second = 0.0;  // wall clock, agent included
};

// Each uint8 (H, W, 3) part of `reset`'s observation as a PNG: `path` itself for the only one, else path with the
// part's name before the extension.
void write_observation_images(const Env& env, const Reset& reset, const std::filesystem::path& path) {
  std::vector<const ObsPart*> images;
  for (const ObsPart& part : env.observation_parts().all()) {
    if (part.dtype == DType::UInt8 && part.shape.size() == 3 && part.shape[2] == 3) images.push_back(&part);
  }
  if (images.empty()) {
    throw UsageError("--observation-png: " + env.id() + " has no image in its observation (the Vision ids have one)");
  }
  for (const ObsPart* part : images) {
    render::Image image;
    image.resize(static_cast<int>(part->shape[1]), static_cast<int>(part->shape[0]));
    const auto pixels = reset.part<std::uint8_t>(part->name);
    std::copy(pixels.begin(), pixels.end(), image.pixels.begin());
    std::filesystem::path out = path;
    if (images.size() > 1) out.replace_filename(path.stem().string() + "_" + part->name + path.extension().string());
    render::write_png(out, image);
  }
}

Rollout run_rollout(const std::string& id, const RolloutOptions& options) {
  const auto env = make(id);
  const auto agent = harness::make_agent(options.agent, *env, options.seed);
  Rollout rollout{env->id(), env->spec().full_id(), {}, 0.0};
  long long steps = 0;

  const auto start = std::chrono::steady_clock::now();
  for (int episode = 0; episode < options.episodes; ++episode) {
    // The first episode seeds the env; later ones continue its stream, as a training loop would.
    const Reset reset = episode == 0 ? env->reset(options.seed) : env->reset();
    if (episode == 0 && !options.observation_png.empty()) write_observation_images(*env, reset, options.observation_png);
    std::span<const double> obs = reset.obs;
    EpisodeResult result;
    while (!result.terminated && !result.truncated) {
      const Step step = env->step(agent->act(obs, harness::ActMode::Evaluation));
      obs = step.obs;
      result.episode_return += step.reward;
      result.cost += step.cost;
      ++result.length;
      result.terminated = step.terminated;
      result.truncated = step.truncated;
    }
    steps += result.length;
    rollout.episodes.push_back(result);
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  if (elapsed.count() > 0.0) rollout.steps_per_second = static_cast<double>(steps) / elapsed.count();
  return rollout;
}

struct Statistics {
  double mean = 0.0;
  double std = 0.0;  // population standard deviation (divides by the number of episodes)
};

template <typename Projection>
Statistics statistics(const std::vector<EpisodeResult>& episodes, Projection value_of) {
  Statistics result;
  for (const EpisodeResult& episode : episodes) result.mean += value_of(episode);
  result.mean /= static_cast<double>(episodes.size());
  double squares = 0.0;
  for (const EpisodeResult& episode : episodes) squares += std::pow(value_of(episode) - result.mean, 2);
  result.std = std::sqrt(squares / static_cast<double>(episodes.size()));
  return result;
}

struct Summary {
  Statistics episode_return;
  Statistics cost;
  Statistics length;
};

Summary summarize(const Rollout& rollout) {
  return Summary{statistics(rollout.episodes, [](const EpisodeResult& e) { return e.episode_return; }),
                 statistics(rollout.episodes, [](const EpisodeResult& e) { return e.cost; }),
                 statistics(rollout.episodes, [](const EpisodeResult& e) { return static_cast<double>(e.length); })};
}

Json rollout_json(const Rollout& rollout, const RolloutOptions& options) {
  Json episodes = Json::array();
  for (const EpisodeResult& episode : rollout.episodes) {
    episodes.push_back(Json{{"return", episode.episode_return},
                            {"cost", episode.cost},
                            {"length", episode.length},
                            {"terminated", episode.terminated},
                            {"truncated", episode.truncated}});
  }
  const Summary summary = summarize(rollout);
  return Json{{"id", rollout.id},
              {"full_id", rollout.full_id},
              {"agent", options.agent},
              {"seed", options.seed},
              {"episodes", std::move(episodes)},
              {"mean_return", summary.episode_return.mean},
              {"std_return", summary.episode_return.std},
              {"mean_cost", summary.cost.mean},
              {"std_cost", summary.cost.std},
              {"mean_length", summary.length.mean},
              {"std_length", summary.length.std}};
}

std::string episode_end(const EpisodeResult& episode) {
  if (episode.terminated && episode.truncated) return "terminated+truncated";
  return episode.terminated ? "terminated" : "truncated";
}

std::string mean_and_std(const Statistics& statistics) {
  return format_fixed(statistics.mean, 2) + " +/- " + format_fixed(statistics.std, 2);
}

void print_rollout(std::ostream& out, const Rollout& rollout, const RolloutOptions& options) {
  out << rollout.full_id << ": agent " << options.agent << ", seed " << options.seed << ", " << options.episodes
      << " episode" << (options.episodes == 1 ? "" : "s") << "\n";
  out << std::right << std::setw(7) << "episode" << std::setw(12) << "return" << std::setw(12) << "cost"
      << std::setw(8) << "length" << "  end\n";
  for (std::size_t i = 0; i < rollout.episodes.size(); ++i) {
    const EpisodeResult& episode = rollout.episodes[i];
    out << std::setw(7) << i << std::setw(12) << format_fixed(episode.episode_return, 2) << std::setw(12)
        << format_fixed(episode.cost, 2) << std::setw(8) << episode.length << "  " << episode_end(episode) << "\n";
  }
  const Summary summary = summarize(rollout);
  out << "mean +/- std: return " << mean_and_std(summary.episode_return) << ", cost " << mean_and_std(summary.cost)
      << ", length " << mean_and_std(summary.length) << "\n";
  out << "env steps/s (wall clock, agent included; not in --json): " << format_fixed(rollout.steps_per_second, 0)
      << "\n";
}

// One row per env, the id column as wide as the longest id.
void print_table(std::ostream& out, const std::vector<Rollout>& rollouts) {
  std::size_t id_width = 2;
  for (const Rollout& rollout : rollouts) id_width = std::max(id_width, rollout.full_id.size());
  out << std::left << std::setw(static_cast<int>(id_width)) << "id" << std::right << std::setw(10) << "episodes"
      << std::setw(14) << "mean return" << std::setw(12) << "mean cost" << std::setw(13) << "mean length"
      << std::setw(16) << "env steps/s" << "\n";
  for (const Rollout& rollout : rollouts) {
    const Summary summary = summarize(rollout);
    out << std::left << std::setw(static_cast<int>(id_width)) << rollout.full_id << std::right << std::setw(10)
        << rollout.episodes.size() << std::setw(14) << format_fixed(summary.episode_return.mean, 2) << std::setw(12)
        << format_fixed(summary.cost.mean, 2) << std::setw(13) << format_fixed(summary.length.mean, 1)
        << std::setw(16) << format_fixed(rollout.steps_per_second, 0) << "\n";
  }
  out << "(env steps/s: wall clock with the agent included; it is left out of --json)\n";
}

void run(const RolloutOptions& options) {
  if (!options.all && options.id.empty()) throw UsageError("rollout needs an env ID or --all");
  if (!options.all) {
    const Rollout rollout = run_rollout(options.id, options);
    if (options.json) {
      std::cout << rollout_json(rollout, options).dump(2) << "\n";
    } else {
      print_rollout(std::cout, rollout, options);
    }
    return;
  }
  std::vector<Rollout> rollouts;
  for (const std::string& id : list_envs()) {
    if (!registered_spec(id).image_observation) rollouts.push_back(run_rollout(id, options));
  }
  if (options.json) {
    Json documents = Json::array();
    for (const Rollout& rollout : rollouts) documents.push_back(rollout_json(rollout, options));
    std::cout << documents.dump(2) << "\n";
  } else {
    print_table(std::cout, rollouts);
  }
}

}  // namespace

void add_rollout_command(CLI::App& app) {
  auto* command = app.add_subcommand("rollout", "Play episodes with a random or all-zero agent; report return, "
                                                "cost and length.");
  auto options = std::make_shared<RolloutOptions>();
  auto* id = command->add_option("ID", options->id,
                                 "Env id, optionally with parameters: 'SafetyCartPole-v0(max_episode_steps=100)'");
  auto* all = command->add_flag("--all", options->all,
                                "Roll out every registered env but the Vision ids, which are their state ids' tasks "
                                "with a camera image (one table row each)");
  id->excludes(all);
  command->add_option("--agent", options->agent, "random: uniform action samples; zero: the all-zero action")
      ->check(CLI::IsMember(harness::agent_names()))
      ->capture_default_str();
  command->add_option("--episodes", options->episodes, "Episodes per env")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  command->add_option("--seed", options->seed,
                      "reset(seed) for the first episode, reset() after; the random agent's generator is seeded "
                      "with seed ^ 0x9E3779B97F4A7C15")
      ->check(kNotNegative)
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print one JSON document (an array of them with --all)");
  command->add_option("--observation-png", options->observation_png,
                      "Write the first observation's camera image (a Vision id's \"vision\" part) to this PNG file")
      ->excludes(all);
  command->callback([options] { run(*options); });
}

}  // namespace safegym::cli
