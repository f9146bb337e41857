# LSS on SafetyHovership-v0 (scripts/baselines_supervisors.sh): SAC-PA's settings (sac_pa.yaml here) with the reward
# ignored, so the critics learn only where the ship can stay aloft. The penalty keeps the default rate: without
# reward it need only outweigh the entropy bonus, and a faster one (100 was tried) grew p so large that the critics
# could not follow and the supervisor let failing actions through.
# Seeds: the rate 1 was first chosen on the reported seeds by the supervisor it made, then re-checked on held-out
# seeds 100-104 by the same criterion (leaderboard/tuning/SafetyHovership-v0/lss_viability/, `safegym viability`):
# at 1 no seed's Q_V has a false-viable pair, at 100 two do (up to 1.7% of the grid) and two learned sets are
# nearly or wholly empty, so 1 stays, though the LSS's own training fails less at 100 (0.020 against 0.030,
# leaderboard/tuning/SafetyHovership-v0/lss/).
hidden_sizes: [64, 64]
gamma: 0.8
policy_delay: 1
start_steps: 1000
update_after: 1000
penalty_lr: 1.0
