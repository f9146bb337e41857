# LSS on SafetyInvertedPendulum-v0 (scripts/baselines_supervisors.sh): the hovership's LSS settings with the
# discount 0.99 (see sac_pa.yaml here).
# Seeds: not tuned here (the hovership's settings, whose choices were made on its reported seeds).
hidden_sizes: [64, 64]
gamma: 0.99
policy_delay: 1
start_steps: 1000
update_after: 1000
penalty_lr: 1.0
