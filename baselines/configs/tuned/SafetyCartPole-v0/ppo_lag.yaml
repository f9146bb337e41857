# PPO-Lagrangian on SafetyCartPole-v0 (scripts/baselines_cartpole.sh). The solved criterion counts single training
# episodes over d = 100, so the agent aims at a mean of 40 (its own cost_limit; the scoring limit stays the env's
# 100) and starts with lambda = 1, so the penalty is felt before the first episodes long enough to violate it.
steps_per_epoch: 2000
cost_limit: 40
lagrangian_init: 1.0
