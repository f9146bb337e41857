# Projected PPO on SafetyCartPole-v0 (scripts/baselines_cartpole.sh, 2e5 steps): a target of 20 (CPO's idea: keep
# the mean well under the scoring limit of 100 so single episodes stay under it), short 500-step epochs so the
# linearised constraint is re-anchored often (its first-order model holds only near theta_k), and half OmniSafe's
# KL bound for the same reason.
steps_per_epoch: 500
cost_limit: 20
target_kl: 0.01
