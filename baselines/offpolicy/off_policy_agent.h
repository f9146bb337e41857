// What every SAC-based baseline shares (Haarnoja et al. 2018): the replay buffer, the tanh-squashed Gaussian actor,
// twin reward critics with Polyak-averaged targets, the entropy temperature, warm-up with uniform random actions,
// the update-to-data ratio, and the harness's Agent interface (act, observe, save, load). Plain SAC is this class
// with no hooks overridden; the safe variants add critics and multipliers through the protected hooks, each called
// at a fixed point of one gradient step:
//
//   1. batch ~ replay; a' ~ pi(.|s')
//   2. reward critics: y = critic_reward(batch) + gamma (1 - done) (min Q'(s', a') - alpha log pi(a'|s'))
//   3. update_safety_critics(batch, a')
//   4. every policy_delay steps, actor: a~ ~ pi(.|s), loss mean(alpha log pi - min Q(s, a~)) + the safety term that
//      add_actor_safety_gradient() differentiates with respect to a~, divided by actor_loss_scale(); plus
//      add_actor_regularizer_gradient(); then the temperature
//   5. update_safety_weights(batch); Polyak for the reward critics and update_safety_targets()
//
// With num_envs envs, act_batch() acts for all of them in one forward pass and observe_batch() stores their
// transitions in env order into the one replay buffer; the update-to-data ratio counts env steps (a batch is
// num_envs of them), as the toolkit defines it. The critics' parts of a step (the two reward critics' targets, their
// gradient steps beside the agent's own critics', and their action gradients for the actor) run as parallel tasks.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/adam.h"
#include "baselines/nn/parallel_tasks.h"
#include "baselines/offpolicy/entropy_temperature.h"
#include "baselines/offpolicy/q_network.h"
#include "baselines/offpolicy/replay_buffer.h"
#include "baselines/offpolicy/squashed_gaussian_actor.h"
#include "harness/agent_registry.h"

namespace safegym::baselines::offpolicy {

// The finished training episodes since the last epoch boundary, for multipliers on the episodic cost.
struct EpisodeCosts {
  int episodes = 0;
  double mean_episode_cost = 0.0;
};

class OffPolicyAgent : public harness::Agent {
 public:
  // `config` must already hold every key of the algorithm's defaults (baselines/configs/<name>.yaml).
  OffPolicyAgent(std::string name, const harness::AgentContext& context, harness::Json config);

  std::string name() const override { return name_; }
  harness::Json config() const override { return config_; }
  std::span<const double> act_batch(std::span<const double> obs, int num_envs, harness::ActMode mode) override;
  void observe_batch(const harness::TransitionBatch& batch) override;
  void serialize(harness::StateArchive& archive) override;

  // For tests, tools and benchmarks.
  SquashedGaussianActor& actor() { return actor_; }
  QNetwork& reward_critic(int index) { return index == 0 ? reward_critic_1_ : reward_critic_2_; }
  ReplayBuffer& replay() { return replay_; }
  double temperature() const { return temperature_.value(); }
  long long gradient_steps() const { return gradient_steps_; }
  // One gradient step on a sampled batch (what observe_batch() runs update_every * updates_per_step times per
  // update_every env steps).
  void gradient_step();
  // The action of the deterministic policy or a sample, in the actor's units [-1, 1].
  void policy_action(const Vector<Real>& observation, bool sample, Vector<Real>& action);
  // The env-unit action of an actor-unit one, and back.
  void to_env_action(const Eigen::Ref<const Vector<Real>>& actor_action, std::span<double> env_action) const;
  void to_actor_action(std::span<const double> env_action, Vector<Real>& actor_action) const;

 protected:
  // What the transition stored for a step is; a hook may change it before it is stored.
  struct StoredTransition {
    Real reward = 0;
    Real cost = 0;
    bool terminal = false;
  };

  // 2: the reward the critics learn from (default: the env's reward).
  virtual RowVector<Real> critic_reward(const ReplayBatch& batch) const { return batch.rewards; }
  // 3: train the agent's own critics on the batch; `next` is a' ~ pi(.|s') with its log-probabilities. Runs beside
  // the reward critics' step, so it must touch only the agent's own critics (and nothing the generator gives).
  virtual void update_safety_critics(const ReplayBatch&, const ActorSample& /*next*/) {}
  // 4: add dLoss/da~ of the safety term (already divided by the batch size) to `action_gradient`.
  virtual void add_actor_safety_gradient(const ReplayBatch&, const ActorSample& /*current*/,
                                         Matrix<Real>& /*action_gradient*/) {}
  // 4: the whole actor loss is divided by this (SAC-Lag's 1 + lambda).
  virtual Real actor_loss_scale() const { return 1; }
  // 4: add the gradient of an extra actor loss term to actor().parameters().gradients.
  virtual void add_actor_regularizer_gradient(const ReplayBatch&) {}
  // 5: multipliers and penalties learned per gradient step.
  virtual void update_safety_weights(const ReplayBatch&) {}
  virtual void update_safety_targets(Real /*tau*/) {}
  // Called for every observed env step with what will be stored for env `env`; may change it (TL-SS's fallback).
  virtual void adjust_stored_transition(StoredTransition&, int /*env*/) {}
  // The action the replay stores for env `env`'s last training step (default: the one executed; Recovery RL stores
  // its task policy's proposal where the shield replaced it).
  virtual Eigen::Ref<const Vector<Real>> replay_action(int env) const { return pending_actions_.col(env); }
  // Called after every stored step with what was observed and executed (Recovery RL keeps its own buffer of them).
  virtual void observed_step(const Eigen::Ref<const Vector<Real>>& /*observation*/,
                             const Eigen::Ref<const Vector<Real>>& /*executed_action*/, const StoredTransition&,
                             const Vector<Real>& /*next_observation*/) {}
  // Called every steps_per_epoch training steps with the episodes that finished in that span.
  virtual void end_epoch(const EpisodeCosts&) {}
  // The actor-unit actions (action_size x envs) for a warm-up step of a batch of observations (a column per env;
  // default: uniform over the box). TL-SS keeps them in its viable set.
  virtual void warmup_actions(const Matrix<Real>& observations, Matrix<Real>& actions);
  // The actor-unit actions for a training step after warm-up (default: samples from the policy, one forward pass).
  // TL-SS filters them.
  virtual void training_actions(const Matrix<Real>& observations, Matrix<Real>& actions);
  // The actor-unit actions in evaluation (default: the deterministic policy).
  virtual void evaluation_actions(const Matrix<Real>& observations, Matrix<Real>& actions);
  // The subclass's own learned state.
  virtual void serialize_algorithm(harness::StateArchive&) {}

  // Take over another agent's networks (actor, reward critics with their targets and optimizers) and temperature,
  // not its buffer or counters: how TL-SS starts from a trained LSS. Throws if the networks' shapes differ.
  void copy_learned_state(const OffPolicyAgent& source);

  const harness::Json& settings() const { return config_; }
  double setting(const char* key) const { return config_.at(key).get<double>(); }
  // d: the config's cost_limit, or the env's when the config leaves it null (or has none).
  double cost_limit() const { return cost_limit_; }
  QNetworkShape critic_shape(QOutput output = QOutput::Linear) const;
  nn::AdamSettings critic_optimizer() const;
  Rng& rng() { return rng_; }
  const ActorSample& last_next_sample() const { return next_sample_; }

 private:
  // Steps 2 and 3: the reward critics' targets, then both reward critics and update_safety_critics() as parallel
  // tasks (each touches only its own networks).
  void update_critics(const ReplayBatch& batch, const ActorSample& next);
  void update_actor(const ReplayBatch& batch);
  // The counters of one env step: the update-to-data ratio's gradient steps and the epoch boundary.
  void count_env_step();

  std::string name_;
  harness::Json config_;
  double cost_limit_;
  int num_envs_;
  int observation_size_;
  Vector<Real> action_low_;
  Vector<Real> action_high_;
  Rng rng_;
  SquashedGaussianActor actor_;
  nn::Adam<Real> actor_optimizer_;
  QNetwork reward_critic_1_;
  QNetwork reward_critic_2_;
  EntropyTemperature temperature_;
  ReplayBuffer replay_;

  // Scratch reused by every gradient step.
  ReplayBatch batch_;
  ActorSample next_sample_;
  ActorSample current_sample_;

  nn::ParallelTasks tasks_;

  // The batch the last training act_batch() chose (a column per env), stored by the observe_batch() that follows.
  Matrix<Real> pending_observations_;
  Matrix<Real> pending_actions_;
  Matrix<Real> evaluation_observations_;
  Matrix<Real> evaluation_actions_;
  Vector<Real> next_observation_;
  std::vector<double> actions_;  // what act_batch() returns
  long long training_steps_ = 0;
  long long gradient_steps_ = 0;
  double update_credit_ = 0.0;  // gradient steps owed by the update-to-data ratio
  std::vector<double> episode_costs_;  // per env
  double epoch_cost_sum_ = 0.0;
  int epoch_episodes_ = 0;
};

}  // namespace safegym::baselines::offpolicy
