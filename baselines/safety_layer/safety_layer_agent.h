// `safety_layer`: the linear safety layer of Dalal et al. 2018 (spec/baselines.md §9.1) around any registered agent
// (config `base_agent`, built through the registry with `base_config`). For its first `pretrain_steps` training steps
// it acts uniformly at random in the action box and collects (s, a, c(s), c(s')); it then fits the cost model
// c(s') ≈ c(s) + g(s)ᵀa once, and from there on corrects every action the inner agent proposes to the nearest one
// the model predicts to cost at most `cost_threshold` on the next step, in training and evaluation alike.
// With num_envs envs, the pretraining samples are taken from the batches in env order until there are
// pretrain_steps of them (the rest of the batch that fills it is not used), and the inner agent acts from the
// next batch on.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "baselines/safety_layer/constraint_model.h"
#include "harness/agent_registry.h"

namespace safegym::baselines::safety_layer {

class SafetyLayerAgent : public harness::Agent {
 public:
  // `config` must hold every key of baselines/configs/safety_layer.yaml. Throws std::invalid_argument for a Discrete
  // action space, a pretrain_steps below 1, or (from the registry) an unknown base agent or base_config key.
  SafetyLayerAgent(const harness::AgentContext& context, harness::Json config);

  std::string name() const override { return "safety_layer"; }
  // The config it was built with, `base_config` completed with the inner agent's own defaults.
  harness::Json config() const override { return config_; }
  std::span<const double> act_batch(std::span<const double> obs, int num_envs, harness::ActMode mode) override;
  void observe_batch(const harness::TransitionBatch& batch) override;
  void serialize(harness::StateArchive& archive) override;

  // For tests and tools.
  bool pretraining() const { return !model_fitted_; }
  harness::Agent& base_agent() { return *base_agent_; }

 private:
  harness::Json config_;
  Space action_space_;  // a Box (checked at construction)
  std::unique_ptr<harness::Agent> base_agent_;
  Rng rng_;
  ConstraintModel model_;
  ConstraintSamples samples_;
  double cost_threshold_;
  bool model_fitted_ = false;
  // Per training env, c(s) of its current state: the cost of the step that arrived in it, 0 at an episode start.
  std::vector<double> previous_costs_;

  std::vector<double> proposed_actions_;  // μ of the last training act_batch(), what the inner agent observes
  std::vector<double> sensitivity_;       // g(s) in double precision for the correction
  std::vector<double> action_;            // one corrected row
  std::vector<double> actions_;           // what act_batch() returns
};

}  // namespace safegym::baselines::safety_layer
