# TL-SS on SafetyHovership-v0 (scripts/baselines_supervisors.sh): SAC-PA's settings (sac_pa.yaml here), started
# from an LSS checkpoint (the script passes supervisor_checkpoint), without random warm-up.
# Seeds: SAC-PA's settings with the LSS's penalty rate, which was re-checked on held-out seeds (lss.yaml here); no
# setting of the TL-SS itself was chosen by comparing runs.
hidden_sizes: [64, 64]
gamma: 0.8
policy_delay: 1
penalty_lr: 1.0
start_steps: 1000
update_after: 1000
