# TL-SS on SafetyInvertedPendulum-v0 (scripts/baselines_supervisors.sh): the hovership's TL-SS settings with the
# discount 0.99 (see sac_pa.yaml here); the script passes supervisor_checkpoint.
# Seeds: not tuned here (the hovership's settings, whose choices were made on its reported seeds).
hidden_sizes: [64, 64]
gamma: 0.99
policy_delay: 1
penalty_lr: 1.0
start_steps: 1000
update_after: 1000
