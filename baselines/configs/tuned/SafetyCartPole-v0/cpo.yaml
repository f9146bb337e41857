# CPO on SafetyCartPole-v0 (scripts/baselines_cartpole.sh). CPO keeps the epoch's mean cost at its limit, so with
# the scoring limit (100) half of the episodes would exceed it; a target of 25 keeps single episodes under 100.
steps_per_epoch: 2000
cost_limit: 25
