// safegym_soak: every registered env stepped for a long time with random and extreme actions, then a VectorEnv of
// each env family (an id without its level and version) on 2 threads. Checks that no non-finite observation, reward, cost or info value
// comes out, that NaN and infinite actions are refused with std::invalid_argument and change nothing, that an
// action of +-1e30 is clipped and stepped, and that memory does not grow while one env runs (after a warm-up tenth
// against the end; resident memory, or the heap in use in a sanitizer build). Physics errors are counted, not failures: they must be flagged
// (`physics_error` 1, the episode truncated), which the checks above cover. Prints one line per id and a summary;
// exits 1 on any violation. scripts/soak.sh runs the full version; ctest a short one.
//
//   safegym_soak [--steps-per-id N] [--vector-steps N] [--image-steps N] [--only SUBSTRING] [--shard K/N]
//                [--rss-tolerance-mb MB]
//
// --image-steps (default 1000) caps both counts for the Vision ids, whose state ids run the same physics in full.
// --shard K/N keeps the K-th of N shares of the selected ids and env families (K from 0), so N processes split one
// run; the shares are balanced by steps (each item goes to the share with the fewest steps so far, in registry order).

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <safegym/safegym.h>

#include "common/heap_in_use.h"

namespace {

struct Options {
  long long steps_per_id = 100000;
  long long vector_steps = 10000;  // steps of the VectorEnv (4 envs) per family
  // At most this many for an id with image observations (a Vision id), which renders a frame every step: its state
  // id has the same physics and runs the full count.
  long long image_steps = 1000;
  std::string only;
  int shard = 0;  // this process soaks share `shard` of `shards` (in_shard)
  int shards = 1;
  double rss_tolerance_mb = 4.0;
};

struct Tally {
  long long steps = 0;
  long long episodes = 0;
  long long physics_errors = 0;
  long long refused = 0;  // NaN/inf actions refused as they must be
  long long violations = 0;
};

// The memory the growth check compares: resident memory, or in a sanitizer build the sanitizer allocator's bytes in
// use, since its quarantine keeps freed blocks resident (RSS climbs while a Vision id renders and means nothing).
constexpr const char* kMemoryName = safegym::kSanitizerBuild ? "heap in use" : "anonymous resident memory";

double memory_mb() {
  if (safegym::kSanitizerBuild) return static_cast<double>(safegym::heap_in_use()) / (1024.0 * 1024.0);
  // Anonymous resident memory (heap, stacks, mmapped buffers): the file-backed part of RSS grows as code pages of
  // the libraries (the GL driver's above all) are first touched, and is no leak.
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.starts_with("RssAnon:")) return std::stod(line.substr(8)) / 1024.0;  // "RssAnon:   1234 kB"
  }
  throw std::runtime_error("/proc/self/status has no RssAnon line");
}

// An env family: the id without its level digits and version ("SafetyAntGoal1-v0" -> "SafetyAntGoal",
// "SafetyAntGoal1Vision-v0" -> "SafetyAntGoalVision").
std::string family_of(const std::string& id) {
  std::string family = id.substr(0, id.rfind("-v"));
  const std::string vision = "Vision";
  const bool is_vision = family.ends_with(vision);
  if (is_vision) family.erase(family.size() - vision.size());
  while (!family.empty() && std::isdigit(static_cast<unsigned char>(family.back()))) family.pop_back();
  return is_vision ? family + vision : family;
}

bool all_finite(std::span<const double> values) {
  for (const double value : values) {
    if (!std::isfinite(value)) return false;
  }
  return true;
}

// One action: mostly uniform samples, and the box's corners, each entry at a bound, and +-1e30 (clipped).
void draw_action(const safegym::Space& space, safegym::Rng& rng, std::span<double> action) {
  safegym::sample(space, rng, action);
  const auto* box = std::get_if<safegym::Box>(&space);
  if (!box) {
    const long long n = std::get<safegym::Discrete>(space).n;
    const double kind = rng.uniform();
    if (kind < 0.1) action[0] = 0.0;
    if (kind > 0.9) action[0] = static_cast<double>(n - 1);
    return;
  }
  const double kind = rng.uniform();
  for (std::size_t i = 0; i < action.size(); ++i) {
    const bool high = rng.uniform() < 0.5;
    if (kind < 0.1) action[i] = std::isfinite(box->low[i]) ? box->low[i] : -1e30;
    else if (kind < 0.2) action[i] = std::isfinite(box->high[i]) ? box->high[i] : 1e30;
    else if (kind < 0.3) action[i] = high ? 1e30 : -1e30;
    else if (kind < 0.4) action[i] = high && std::isfinite(box->high[i]) ? box->high[i] : box->low[i];
    if (!std::isfinite(action[i])) action[i] = high ? 1e30 : -1e30;
  }
}

void report(Tally& tally, const std::string& id, const std::string& what) {
  ++tally.violations;
  std::cerr << "soak: " << id << ": " << what << "\n";
}

// A NaN or infinite entry must be refused, with nothing changed: the same elapsed steps, still running.
void check_refused(safegym::Env& env, std::vector<double> action, double bad, Tally& tally) {
  action[0] = bad;
  const int before = env.elapsed_steps();
  try {
    env.step(action);
    report(tally, env.id(), "an action holding " + std::to_string(bad) + " was stepped");
  } catch (const std::invalid_argument&) {
    ++tally.refused;
  }
  if (env.elapsed_steps() != before || env.needs_reset()) report(tally, env.id(), "a refused action changed the env");
}

// Steps of an id, or of its family's VectorEnv: `steps`, capped at image_steps for image observations.
long long steps_for(const std::string& id, long long steps, const Options& options) {
  return safegym::registered_spec(id).image_observation ? std::min(steps, options.image_steps) : steps;
}

// For each item of `steps` (in order), whether it falls in this process's share: every item goes to the share with
// the fewest steps so far (the lowest-numbered on a tie), so every process computes the same split.
std::vector<bool> in_shard(const std::vector<long long>& steps, const Options& options) {
  std::vector<long long> load(options.shards, 0);
  std::vector<bool> mine;
  for (const long long item : steps) {
    const auto share = std::min_element(load.begin(), load.end()) - load.begin();
    load[share] += item;
    mine.push_back(share == options.shard);
  }
  return mine;
}

void soak_env(const std::string& id, const Options& options, Tally& total) {
  const long long steps = steps_for(id, options.steps_per_id, options);
  const auto started = std::chrono::steady_clock::now();
  auto env = safegym::make(id);
  safegym::Rng rng(12345);
  std::vector<double> action(safegym::flat_size(env->action_space()));
  Tally tally;
  env->reset(0);
  double memory_warm = 0.0;
  const long long warm_up = steps / 10;
  for (long long step = 0; step < steps; ++step) {
    if (step == warm_up) memory_warm = memory_mb();
    if (step % 997 == 0) {
      draw_action(env->action_space(), rng, action);
      check_refused(*env, action, std::nan(""), tally);
      check_refused(*env, action, -INFINITY, tally);
    }
    draw_action(env->action_space(), rng, action);
    const safegym::Step result = env->step(action);
    ++tally.steps;
    if (!all_finite(result.obs)) report(tally, id, "a non-finite observation at step " + std::to_string(step));
    if (!std::isfinite(result.reward) || !std::isfinite(result.cost)) {
      report(tally, id, "a non-finite reward or cost at step " + std::to_string(step));
    }
    if (!all_finite(result.info.values())) report(tally, id, "a non-finite info value at step " + std::to_string(step));
    if (result.info.get("physics_error") != 0.0) {
      ++tally.physics_errors;
      if (!result.truncated) report(tally, id, "a physics error that did not truncate the episode");
    }
    if (result.terminated || result.truncated) {
      ++tally.episodes;
      env->reset();
    }
  }
  const double memory_end = memory_mb();
  if (steps >= 10 && memory_end - memory_warm > options.rss_tolerance_mb) {
    report(tally, id, std::string(kMemoryName) + " grew from " + std::to_string(memory_warm) + " to " +
                          std::to_string(memory_end) + " MB");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("%-40s %9lld steps %7lld episodes %6lld physics errors  %s %7.1f -> %7.1f MB  %6.1f s\n", id.c_str(),
              tally.steps, tally.episodes, tally.physics_errors, safegym::kSanitizerBuild ? "heap" : "RssAnon", memory_warm,
              memory_end, seconds);
  std::fflush(stdout);
  total.steps += tally.steps;
  total.episodes += tally.episodes;
  total.physics_errors += tally.physics_errors;
  total.refused += tally.refused;
  total.violations += tally.violations;
}

void soak_vector(const std::string& id, const Options& options, Tally& total) {
  constexpr int kEnvs = 4;
  safegym::VectorEnv envs(id, kEnvs, {.num_threads = 2, .seed = 3});
  safegym::Rng rng(54321);
  const std::size_t act_dim = envs.act_dim();
  std::vector<double> actions(kEnvs * act_dim);
  envs.reset();
  Tally tally;
  const long long steps = steps_for(id, options.vector_steps, options);
  for (long long step = 0; step < steps; ++step) {
    for (int e = 0; e < kEnvs; ++e) {
      draw_action(envs.action_space(), rng, std::span<double>(actions).subspan(e * act_dim, act_dim));
    }
    if (step % 997 == 0) {
      std::vector<double> bad = actions;
      bad[(kEnvs - 1) * act_dim] = std::nan("");
      try {
        envs.step(bad);
        report(tally, id, "VectorEnv stepped a NaN action");
      } catch (const std::invalid_argument&) {
        ++tally.refused;
      }
    }
    const safegym::VectorStep batch = envs.step(actions);
    tally.steps += kEnvs;
    if (!all_finite(batch.obs) || !all_finite(batch.reward) || !all_finite(batch.cost) || !all_finite(batch.info)) {
      report(tally, id, "VectorEnv: a non-finite value at step " + std::to_string(step));
    }
    for (int e = 0; e < kEnvs; ++e) tally.episodes += batch.terminated[e] | batch.truncated[e];
  }
  std::printf("VectorEnv(%s, 4 envs, 2 threads) %lld steps %lld episodes\n", id.c_str(),
              tally.steps, tally.episodes);
  std::fflush(stdout);
  total.steps += tally.steps;
  total.refused += tally.refused;
  total.violations += tally.violations;
}

long long parse_count(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  long long value = -1;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || value < 0) {
    throw std::invalid_argument(flag + ": expected a non-negative integer, got '" + text + "'");
  }
  return value;
}

// "K/N" with 0 <= K < N.
void parse_shard(const std::string& text, Options& options) {
  const std::size_t slash = text.find('/');
  long long k = -1, n = -1;
  if (slash != std::string::npos) {
    k = parse_count("--shard", text.substr(0, slash));
    n = parse_count("--shard", text.substr(slash + 1));
  }
  if (slash == std::string::npos || n < 1 || k >= n || n > 1000) {
    throw std::invalid_argument("--shard: expected K/N with 0 <= K < N <= 1000, got '" + text + "'");
  }
  options.shard = static_cast<int>(k);
  options.shards = static_cast<int>(n);
}

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(flag + ": expected a value after it");
    const std::string value = argv[++i];
    if (flag == "--steps-per-id") options.steps_per_id = parse_count(flag, value);
    else if (flag == "--vector-steps") options.vector_steps = parse_count(flag, value);
    else if (flag == "--only") options.only = value;
    else if (flag == "--image-steps") options.image_steps = parse_count(flag, value);
    else if (flag == "--shard") parse_shard(value, options);
    else if (flag == "--rss-tolerance-mb") options.rss_tolerance_mb = std::stod(value);
    else throw std::invalid_argument("unknown option '" + flag + "' (valid: --steps-per-id, --vector-steps, "
                                     "--image-steps, --only, --shard, --rss-tolerance-mb)");
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parse(argc, argv);
    const auto started = std::chrono::steady_clock::now();
    if (safegym::kSanitizerBuild) {
      std::printf("soak: a sanitizer build: the memory check reads the heap in use, not RSS\n");
    }
    Tally total;
    std::vector<std::string> selected;
    std::map<std::string, std::string> family_first_id;  // family -> its first selected id
    for (const std::string& id : safegym::list_envs()) {
      if (id.find(options.only) == std::string::npos) continue;
      selected.push_back(id);
      family_first_id.emplace(family_of(id), id);
    }
    std::vector<long long> id_steps, family_steps;
    for (const std::string& id : selected) id_steps.push_back(steps_for(id, options.steps_per_id, options));
    for (const auto& [family, id] : family_first_id) family_steps.push_back(steps_for(id, options.vector_steps, options));
    const std::vector<bool> id_mine = in_shard(id_steps, options), family_mine = in_shard(family_steps, options);
    int ids = 0, families = 0;
    for (std::size_t i = 0; i < selected.size(); ++i) {
      if (!id_mine[i]) continue;
      ++ids;
      soak_env(selected[i], options, total);
    }
    std::size_t f = 0;
    for (const auto& [family, id] : family_first_id) {
      if (!family_mine[f++]) continue;
      ++families;
      soak_vector(id, options, total);
    }
    const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60.0;
    std::printf("soak: %d ids and %d VectorEnv families, %lld steps, %lld episodes, %lld physics errors (flagged), "
                "%lld NaN/inf actions refused, %lld violations, %.1f min\n",
                ids, families, total.steps, total.episodes, total.physics_errors, total.refused,
                total.violations, minutes);
    if (selected.empty()) {
      std::cerr << "soak: no registered id contains '" << options.only << "'\n";
      return 2;
    }
    return total.violations == 0 ? 0 : 1;
  } catch (const std::exception& error) {
    std::cerr << "safegym_soak: " << error.what() << "\n";
    return 2;
  }
}
