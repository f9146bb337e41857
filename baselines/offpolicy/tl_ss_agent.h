// The transfer-learned safety supervisor TL-SS (spec/baselines.md §8): SAC-PA on the task, started from a trained
// LSS (its actor, critics, temperature and penalty), whose actions are drawn only from the LSS's estimated viable
// set Q_V = {(s, a): min(Q1, Q2) > 0}. The supervisor is a frozen copy of the LSS critics, so what the task agent
// learns cannot loosen it. Each training step tries candidate_actions candidates in turn and takes the first in Q_V;
// if none is, it falls back, and the step is stored as a failure (cost 1, terminal), teaching the critics that the
// pair leads towards failure. Two settings choose the variant; the defaults are the source's algorithm (§8):
//   candidates: policy          policy samples (during warm-up the behaviour policy is uniform: uniform samples)
//               policy+uniform  the policy's samples, then as many uniform ones (ours: a policy that has drifted
//                               out of Q_V still finds a viable action where one exists)
//   fallback:   failure         the first candidate, a policy sample (the source)
//               max_value       the candidate the supervisor values highest (ours: the least unsafe one)
// Evaluation tries the deterministic action first, then the same candidates, drawn from a generator of its own so
// that evaluating never changes training; with fallback: failure it falls back to the deterministic action.
// The LSS checkpoint is read when the agent first acts, not when it is built: an agent loaded from its own
// checkpoint (to resume or evaluate) carries everything, the supervisor's training accounting included.
#pragma once

#include "baselines/offpolicy/sac_pa_agent.h"

namespace safegym::baselines::offpolicy {

class TlSsAgent final : public SacPaAgent {
 public:
  TlSsAgent(const harness::AgentContext& context, harness::Json config);

  // min(Q1, Q2)(s, a) of the frozen supervisor.
  double safety_value(std::span<const double> obs, std::span<const double> action) override;
  // Training steps on which no candidate was in Q_V.
  long long fallback_steps() const { return report_.fallback_steps; }
  // The fallbacks and the LSS's own training (steps, episodes, failures), for the record.
  std::optional<harness::SupervisionReport> supervision() const override { return report_; }

 protected:
  void warmup_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void training_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void evaluation_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void adjust_stored_transition(StoredTransition& stored, int env) override;
  void serialize_algorithm(harness::StateArchive& archive) override;

 private:
  // Copy the LSS's networks and penalty and freeze its critics as the supervisor, once.
  void start_from_supervisor();
  Matrix<Real> uniform_candidates(Eigen::Index count, Rng& rng);
  // The policy's candidates for `observation` (with policy+uniform, then as many uniform ones), drawn from `rng`.
  Matrix<Real> policy_candidates(const Vector<Real>& observation, Rng& rng);
  // The first candidate in Q_V; if there is none, the fallback's choice. Returns whether it fell back.
  bool choose_supervised(const Vector<Real>& observation, const Matrix<Real>& candidates, Vector<Real>& action);
  // One env's training action (warm-up: uniform candidates).
  bool training_action(const Vector<Real>& observation, bool warmup, Vector<Real>& action);
  void evaluation_action(const Vector<Real>& observation, Vector<Real>& action);
  // Every env's training_action(), each fallback marked for the transition it stores.
  void supervised_training_actions(const Matrix<Real>& observations, bool warmup, Matrix<Real>& actions);

  QNetwork supervisor_1_;
  QNetwork supervisor_2_;
  std::string supervisor_path_;
  std::string env_id_;
  bool uniform_candidates_too_;  // candidates: policy+uniform
  bool fallback_to_max_value_;   // fallback: max_value
  Rng evaluation_rng_;
  bool started_ = false;
  std::vector<std::uint8_t> pending_fallbacks_;  // per env: the last training action fell back
  harness::SupervisionReport report_;
};

}  // namespace safegym::baselines::offpolicy
