// The harness loop: train an agent on an env for a step budget, evaluate it every `eval_every` steps on a separate
// env instance, and log every training episode and every evaluation. A budget of 0 evaluates a fixed policy once.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "harness/agent.h"

namespace safegym::harness {

struct Protocol {
  long long steps = 0;       // training budget in env steps; 0 = evaluate only
  long long eval_every = 0;  // training steps between evaluations (>= 1)
  int eval_episodes = 0;     // K, episodes per evaluation (>= 1)
  double cost_limit = 0.0;   // d: an episode with cost > d is a violation
  // Training envs stepped as one batch (steps and eval_every must be multiples of it). Results depend on it; 1 is
  // the single-env loop every record before it was made with.
  int num_envs = 1;

  bool operator==(const Protocol&) const = default;
};

struct EpisodeLog {
  double episode_return = 0.0;  // undiscounted
  double cost = 0.0;
  int length = 0;
  bool terminated = false;
  bool truncated = false;
  bool failure = false;    // hard-constraint env and cost > 0 (see docs/scoring.md)
  long long end_step = 0;  // training episodes: the training step count when the episode ended

  bool operator==(const EpisodeLog&) const = default;
};

struct Evaluation {
  long long step = 0;  // training steps taken before this evaluation
  std::vector<EpisodeLog> episodes;

  bool operator==(const Evaluation&) const = default;
};

struct RunLog {
  std::vector<EpisodeLog> training_episodes;  // finished episodes only
  long long training_steps = 0;               // every step, the unfinished last episode's included
  double training_cost = 0.0;                 // likewise
  std::vector<Evaluation> evaluations;        // at steps 0, E, 2E, ... and at the end of the budget

  bool operator==(const RunLog&) const = default;
};

// What the loop reports while it runs, at most every kProgressInterval training steps and after each evaluation.
struct SessionTiming;
struct Progress {
  long long step = 0;
  long long total_steps = 0;
  const Evaluation* last_evaluation = nullptr;  // null before the first one
  const SessionTiming* timing = nullptr;        // where the session's time went so far
};
using ProgressCallback = std::function<void(const Progress&)>;

// The seeds of the K evaluation episodes of a run with seed `seed`: the same for every evaluation of the run
// (so successive evaluations differ only by the policy), distinct from the training env's seed.
std::vector<std::uint64_t> evaluation_seeds(std::uint64_t seed, int episodes);

// The seed of training episode `index` (0, 1, ...) of a run with seed `seed`. Every training episode is reset with
// its own seed, so the training env is rebuilt from the episode's seed and actions when a run resumes.
std::uint64_t training_episode_seed(std::uint64_t seed, long long index);

// An episode of a hard-constraint env with cost > 0 (docs/scoring.md).
bool is_failure(const EnvSpec& spec, double episode_cost);

// One evaluation: the agent's deterministic policy for one episode per seed, episode k reset with seeds[k]. `step` is
// the training step count it is labelled with.
Evaluation evaluate_policy(Agent& agent, Env& env, const std::vector<std::uint64_t>& seeds, long long step);
// The same K episodes as one batch on a VectorEnv of K envs (env k reset with seeds[k]), the agent acting for all K at
// once until every episode has ended (rows whose episode ended keep being acted for and stepped, and are ignored).
// What vectorised runs (num_envs > 1) evaluate with; an agent whose evaluation draws random numbers draws them for
// the whole batch, so the records differ from evaluate_policy()'s.
Evaluation evaluate_policy_batch(Agent& agent, VectorEnv& envs, const std::vector<std::uint64_t>& seeds,
                                 long long step);

// Training env: episode k reset with training_episode_seed(seed, k). Evaluation env: its own instance built from the
// same id, episode k reset with evaluation_seeds(seed, K)[k]. (A TrainingSession run to its end.)
RunLog run_protocol(Agent& agent, const std::string& env_id, std::uint64_t seed, const Protocol& protocol,
                    const ProgressCallback& progress = {}, int threads = 1);

}  // namespace safegym::harness
