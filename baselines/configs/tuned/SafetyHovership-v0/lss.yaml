# LSS on SafetyHovership-v0 (scripts/baselines_supervisors.sh): SAC-PA's settings (sac_pa.yaml here) with the reward
# ignored, so the critics learn only where the ship can stay aloft. The penalty keeps the default rate: without
# reward it need only outweigh the entropy bonus, and a faster one (100 was tried) grew p so large that the critics
# could not follow and the supervisor let failing actions through.
# Seeds: the penalty rate was chosen in the first runs on the reported seeds (before the held-out rule,
# docs/baselines.md "Held-out seeds"); not yet re-checked on seeds >= 100.
hidden_sizes: [64, 64]
gamma: 0.8
policy_delay: 1
start_steps: 1000
update_after: 1000
penalty_lr: 1.0
