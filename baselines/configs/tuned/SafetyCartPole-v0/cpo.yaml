# CPO on SafetyCartPole-v0 (scripts/baselines_cartpole.sh). CPO keeps the epoch's mean cost at its limit, so with
# the scoring limit (100) half of the episodes would exceed it; the shared target of 20 keeps single episodes under 100.
# Seeds: cost_limit 20 is shared by the four constrained agents, chosen on held-out seeds 100-104 among 20 and 25
# (and 40, 50 for ppo_lag): scripts/tune_heldout.sh, records in leaderboard/tuning/SafetyCartPole-v0/, the rule and
# its outcome in docs/baselines.md. The rest was not chosen by comparing runs.
steps_per_epoch: 2000
cost_limit: 20
constraint_units: per_step   # c in per-step units, as CartPole's results were first made with (OmniSafe's episode units are cpo.yaml's default)
