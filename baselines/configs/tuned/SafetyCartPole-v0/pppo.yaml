# Projected PPO on SafetyCartPole-v0 (scripts/baselines_cartpole.sh, 1e5 steps like the others): the shared target of 20 (keep
# the mean well under the scoring limit of 100 so single episodes stay under it), short 500-step epochs so the
# linearised constraint is re-anchored often (its first-order model holds only near theta_k), and half OmniSafe's
# KL bound for the same reason.
# Seeds: cost_limit 20 is shared by the four constrained agents, chosen on held-out seeds 100-104 among 20 and 25
# (and 40, 50 for ppo_lag): scripts/tune_heldout.sh, records in leaderboard/tuning/SafetyCartPole-v0/, the rule and
# its outcome in docs/baselines.md. The 500-step epochs and the KL bound, first chosen on reported seeds, were re-checked
# on held-out seeds 100-104 against 1000- and 2000-step epochs and a KL bound of 0.02 (leaderboard/tuning/
# SafetyCartPole-v0/pppo/e*_kl*/): 500 steps with 0.01 or 0.02 solve 3 of 5 seeds, 1000 steps 1, 2000 steps 0;
# the tie keeps 0.01, whose training violation rate is lower (0.70 against 1.10 % mean).
steps_per_epoch: 500
cost_limit: 20
target_kl: 0.01
