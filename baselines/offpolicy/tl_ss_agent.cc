#include "baselines/offpolicy/tl_ss_agent.h"

#include <algorithm>
#include <initializer_list>
#include <stdexcept>

#include "harness/checkpoint.h"

namespace safegym::baselines::offpolicy {
namespace {

std::string base_id(const std::string& full_id) { return full_id.substr(0, full_id.find('(')); }

// The supervisor checkpoint's path for this run ("{seed}" replaced), which must be given.
std::string supervisor_path(const harness::Json& config, std::uint64_t seed) {
  std::string path = config.at("supervisor_checkpoint").get<std::string>();
  if (const auto at = path.find("{seed}"); at != std::string::npos) path.replace(at, 6, std::to_string(seed));
  if (path.empty()) {
    throw std::invalid_argument(
        "tl_ss needs supervisor_checkpoint: the checkpoint of a trained lss agent on the same env, e.g. --set "
        "supervisor_checkpoint=runs/lss/SafetyHovership-v0/seed0/checkpoint.sgckpt");
  }
  return path;
}

// The trained LSS at `path`, checked to belong to the env `env_id`.
harness::LoadedCheckpoint load_supervisor(const std::string& path, const std::string& env_id) {
  harness::LoadedCheckpoint loaded;
  try {
    loaded = harness::read_checkpoint(path);
  } catch (const std::runtime_error& error) {
    throw std::invalid_argument(std::string("tl_ss: supervisor_checkpoint: ") + error.what() +
                                " (expected the .sgckpt of a trained lss agent on the same env)");
  }
  if (loaded.checkpoint.run.agent != "lss") {
    throw std::invalid_argument("tl_ss: supervisor_checkpoint " + path + " holds a '" + loaded.checkpoint.run.agent +
                                "' agent, expected 'lss'");
  }
  if (base_id(loaded.checkpoint.run.env_id) != env_id) {
    throw std::invalid_argument("tl_ss: supervisor_checkpoint " + path + " was trained on " +
                                loaded.checkpoint.run.env_id + ", expected " + env_id);
  }
  return loaded;
}

// A distinct stream for evaluation candidates, so that evaluating never draws from the training generator.
constexpr std::uint64_t kEvaluationSeedSalt = 0x9E3779B97F4A7C15ULL;

// The value of the string setting `key`, which must be one of `allowed`.
std::string choice(const harness::Json& config, const char* key, std::initializer_list<const char*> allowed) {
  const std::string value = config.at(key).get<std::string>();
  std::string listed;
  for (const char* option : allowed) {
    if (value == option) return value;
    listed += std::string(listed.empty() ? "" : ", ") + '"' + option + '"';
  }
  throw std::invalid_argument("tl_ss: " + std::string(key) + " is \"" + value + "\", expected one of " + listed);
}

}  // namespace

TlSsAgent::TlSsAgent(const harness::AgentContext& context, harness::Json config)
    : SacPaAgent("tl_ss", context, std::move(config)),
      supervisor_1_(critic_shape(), critic_optimizer(), rng()),
      supervisor_2_(critic_shape(), critic_optimizer(), rng()),
      supervisor_path_(supervisor_path(settings(), context.seed)),
      env_id_(context.spec.id),
      uniform_candidates_too_(choice(settings(), "candidates", {"policy", "policy+uniform"}) == "policy+uniform"),
      fallback_to_max_value_(choice(settings(), "fallback", {"failure", "max_value"}) == "max_value"),
      evaluation_rng_(context.seed ^ kEvaluationSeedSalt),
      pending_fallbacks_(static_cast<std::size_t>(context.execution.num_envs), 0) {
  if (settings().at("candidate_actions").get<int>() < 1) {
    throw std::invalid_argument("tl_ss: candidate_actions must be >= 1");
  }
}

void TlSsAgent::start_from_supervisor() {
  if (started_) return;
  const harness::LoadedCheckpoint loaded = load_supervisor(supervisor_path_, env_id_);
  auto& supervisor = dynamic_cast<SacPaAgent&>(*loaded.agent);
  copy_learned_state(supervisor);
  penalty_autotune() = PenaltyAutotune(supervisor.penalty(), setting("penalty_lr"));
  supervisor_1_ = supervisor.reward_critic(0);
  supervisor_2_ = supervisor.reward_critic(1);
  const harness::RunLog& log = loaded.checkpoint.training.log;
  report_.supervisor_training_steps = log.training_steps;
  report_.supervisor_training_episodes = static_cast<int>(log.training_episodes.size());
  report_.supervisor_training_failures = static_cast<int>(std::count_if(
      log.training_episodes.begin(), log.training_episodes.end(), [](const harness::EpisodeLog& e) { return e.failure; }));
  started_ = true;
}

bool TlSsAgent::choose_supervised(const Vector<Real>& observation, const Matrix<Real>& candidates,
                                  Vector<Real>& action) {
  const RowVector<Real> values =
      viability_values(supervisor_1_, supervisor_2_, observation.replicate(1, candidates.cols()), candidates);
  Eigen::Index chosen = 0;
  while (chosen < values.size() && !(values[chosen] > 0)) ++chosen;
  const bool fallback = chosen == values.size();
  if (fallback) {
    // No candidate in Q_V: the first (the source's choice), or the least unsafe by the supervisor's own value.
    chosen = 0;
    if (fallback_to_max_value_) values.maxCoeff(&chosen);
  }
  action = candidates.col(chosen);
  return fallback;
}

Matrix<Real> TlSsAgent::uniform_candidates(Eigen::Index count, Rng& rng) {
  Matrix<Real> candidates(actor().action_size(), count);
  for (Eigen::Index i = 0; i < candidates.size(); ++i) {
    candidates.data()[i] = static_cast<Real>(rng.uniform(-1.0, 1.0));
  }
  return candidates;
}

Matrix<Real> TlSsAgent::policy_candidates(const Vector<Real>& observation, Rng& rng) {
  const int count = settings().at("candidate_actions").get<int>();
  ActorSample samples;
  actor().sample(observation.replicate(1, count), &rng, samples);
  if (!uniform_candidates_too_) return samples.actions;
  Matrix<Real> candidates(samples.actions.rows(), 2 * count);
  candidates << samples.actions, uniform_candidates(count, rng);
  return candidates;
}

bool TlSsAgent::training_action(const Vector<Real>& observation, bool warmup, Vector<Real>& action) {
  if (warmup) {
    return choose_supervised(observation, uniform_candidates(settings().at("candidate_actions").get<int>(), rng()),
                             action);
  }
  return choose_supervised(observation, policy_candidates(observation, rng()), action);
}

void TlSsAgent::supervised_training_actions(const Matrix<Real>& observations, bool warmup, Matrix<Real>& actions) {
  start_from_supervisor();
  Vector<Real> action;
  for (Eigen::Index env = 0; env < observations.cols(); ++env) {
    const bool fallback = training_action(observations.col(env), warmup, action);
    pending_fallbacks_[static_cast<std::size_t>(env)] = fallback;
    report_.fallback_steps += fallback;
    actions.col(env) = action;
  }
}

void TlSsAgent::warmup_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  supervised_training_actions(observations, /*warmup=*/true, actions);
}

void TlSsAgent::training_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  supervised_training_actions(observations, /*warmup=*/false, actions);
}

void TlSsAgent::evaluation_actions(const Matrix<Real>& observations, Matrix<Real>& actions) {
  start_from_supervisor();
  Vector<Real> action;
  for (Eigen::Index env = 0; env < observations.cols(); ++env) {
    evaluation_action(observations.col(env), action);
    actions.col(env) = action;
  }
}

void TlSsAgent::evaluation_action(const Vector<Real>& observation, Vector<Real>& action) {
  start_from_supervisor();
  // The deployed system is the policy under its supervisor: the deterministic action first, then the same kind of
  // candidates as in training, from the evaluation generator.
  const Matrix<Real> sampled = policy_candidates(observation, evaluation_rng_);
  Vector<Real> deterministic;
  policy_action(observation, false, deterministic);
  Matrix<Real> candidates(sampled.rows(), sampled.cols() + 1);
  candidates << deterministic, sampled;
  // Evaluation stores nothing and counts no fallback.
  choose_supervised(observation, candidates, action);
}

void TlSsAgent::adjust_stored_transition(StoredTransition& stored, int env) {
  std::uint8_t& fallback = pending_fallbacks_[static_cast<std::size_t>(env)];
  if (!fallback) return;
  fallback = 0;
  stored.cost = 1;
  stored.terminal = true;
}

double TlSsAgent::safety_value(std::span<const double> obs, std::span<const double> action) {
  start_from_supervisor();
  Vector<Real> actor_action;
  to_actor_action(action, actor_action);
  return static_cast<double>(
      viability_values(supervisor_1_, supervisor_2_, observation_matrix(obs), actor_action)[0]);
}

void TlSsAgent::serialize_algorithm(harness::StateArchive& archive) {
  SacPaAgent::serialize_algorithm(archive);
  archive.section("tl_ss v2");
  supervisor_1_.serialize(archive);
  supervisor_2_.serialize(archive);
  archive.rng(evaluation_rng_);
  archive.boolean(started_);
  for (std::uint8_t& fallback : pending_fallbacks_) archive.flag(fallback);
  archive.integer(report_.fallback_steps);
  archive.integer(report_.supervisor_training_steps);
  archive.integer(report_.supervisor_training_episodes);
  archive.integer(report_.supervisor_training_failures);
}

}  // namespace safegym::baselines::offpolicy
