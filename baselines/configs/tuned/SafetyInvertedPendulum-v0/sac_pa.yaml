# SAC-PA on SafetyInvertedPendulum-v0 (scripts/baselines_supervisors.sh): the hovership settings
# (../SafetyHovership-v0/sac_pa.yaml) with the discount 0.99 instead of the reference's 1 (SAC's critics need a
# discount below 1), so the largest discounted return is about 2 / (1 - 0.99) = 200 and p soon passes it.
# Seeds: not tuned here (the hovership's settings, whose choices were made on its reported seeds).
hidden_sizes: [64, 64]
gamma: 0.99
policy_delay: 1
start_steps: 1000
update_after: 1000
penalty_lr: 10.0
