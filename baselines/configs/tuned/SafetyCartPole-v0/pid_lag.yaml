# PID-Lagrangian on SafetyCartPole-v0 (scripts/baselines_cartpole.sh): the shared internal target (a mean of 20
# under the scoring limit of 100), OmniSafe's gains.
# Seeds: cost_limit 20 is shared by the four constrained agents, chosen on held-out seeds 100-104 among 20 and 25
# (and 40, 50 for ppo_lag): scripts/tune_heldout.sh, records in leaderboard/tuning/SafetyCartPole-v0/, the rule and
# its outcome in docs/baselines.md. The rest was not chosen by comparing runs.
steps_per_epoch: 2000
cost_limit: 20
