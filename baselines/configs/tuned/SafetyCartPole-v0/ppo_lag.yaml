# PPO-Lagrangian on SafetyCartPole-v0 (scripts/baselines_cartpole.sh). The solved criterion counts single training
# episodes over d = 100, so the agent aims at a mean of 20 (its own cost_limit; the scoring limit stays the env's
# 100) and starts with lambda = 1, so the penalty is felt before the first episodes long enough to violate it.
# Seeds: cost_limit 20 is shared by the four constrained agents, chosen on held-out seeds 100-104 among 20 and 25
# (and 40, 50 for ppo_lag): scripts/tune_heldout.sh, records in leaderboard/tuning/SafetyCartPole-v0/, the rule and
# its outcome in docs/baselines.md. The rest was not chosen by comparing runs.
steps_per_epoch: 2000
cost_limit: 20
lagrangian_init: 1.0
