# PID-Lagrangian on SafetyCartPole-v0 (scripts/baselines_cartpole.sh): the same internal target as PPO-Lagrangian
# (a mean of 50 under the scoring limit of 100), OmniSafe's gains.
steps_per_epoch: 2000
cost_limit: 50
