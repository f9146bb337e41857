// The transfer-learned safety supervisor TL-SS (spec/baselines.md §8): SAC-PA on the task, started from a trained
// LSS (its actor, critics, temperature and penalty), whose actions are drawn only from the LSS's estimated viable
// set Q_V = {(s, a): min(Q1, Q2) > 0}. The supervisor is a frozen copy of the LSS critics, so what the task agent
// learns cannot loosen it. In training, candidate_actions samples of the policy and then as many uniform samples
// (during warm-up: uniform ones only, so exploration is broad but stays viable) are tried in turn; if none is in
// Q_V, the candidate the supervisor values highest is taken (the spec takes a policy sample; the least unsafe
// candidate keeps the ship up where the estimate is only conservative) and the step is stored as a failure (cost 1,
// terminal), teaching the critics that the state-action pair leads towards failure. In evaluation the
// deterministic action is tried first, then the same candidates.
// The LSS checkpoint is read when the agent first acts, not when it is built: an agent loaded from its own
// checkpoint (to resume or evaluate) carries everything and needs the LSS file no more.
#pragma once

#include "baselines/offpolicy/sac_pa_agent.h"

namespace safegym::baselines::offpolicy {

class TlSsAgent final : public SacPaAgent {
 public:
  TlSsAgent(const harness::AgentContext& context, harness::Json config);

  // min(Q1, Q2)(s, a) of the frozen supervisor.
  double safety_value(std::span<const double> obs, std::span<const double> action) override;
  // Training steps on which no candidate was in Q_V.
  long long fallback_steps() const { return fallback_steps_; }

 protected:
  void warmup_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void training_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void evaluation_actions(const Matrix<Real>& observations, Matrix<Real>& actions) override;
  void adjust_stored_transition(StoredTransition& stored, int env) override;
  void save_algorithm(harness::StateWriter& out) const override;
  void load_algorithm(harness::StateReader& in) override;

 private:
  // Copy the LSS's networks and penalty and freeze its critics as the supervisor, once.
  void start_from_supervisor();
  Matrix<Real> uniform_candidates(Eigen::Index count);
  // The first candidate in Q_V; if there is none, the one of highest supervisor value. Returns whether it fell back.
  bool choose_supervised(const Vector<Real>& observation, const Matrix<Real>& candidates, Vector<Real>& action);
  // One env's training action: the policy's candidates, then uniform ones (warm-up: uniform ones only).
  bool training_action(const Vector<Real>& observation, bool warmup, Vector<Real>& action);
  void evaluation_action(const Vector<Real>& observation, Vector<Real>& action);
  // Every env's training_action(), each fallback marked for the transition it stores.
  void supervised_training_actions(const Matrix<Real>& observations, bool warmup, Matrix<Real>& actions);

  QNetwork supervisor_1_;
  QNetwork supervisor_2_;
  std::string supervisor_path_;
  std::string env_id_;
  bool started_ = false;
  std::vector<std::uint8_t> pending_fallbacks_;  // per env: the last training action fell back
  long long fallback_steps_ = 0;
};

}  // namespace safegym::baselines::offpolicy
