# WCSAC on SafetyPointGoal1-v0 at cost limit 15 (scripts/baselines_point_goal1_wcsac.sh; the risk level is set by
# the script): the Freiburg toolkit's comparison settings (spec/baselines.md §7.4: lr 1e-3 for every learner,
# batch 256, tau 0.005, gamma 0.99, 256x256 networks, update-to-data ratio 1). Risk level 1 is the toolkit's
# SAC-Lag, the per-step form. Not tuned: every value is the toolkit's or wcsac.yaml's default.
# Seeds: not tuned (no setting was chosen by comparing runs).
hidden_sizes: [256, 256]    # the toolkit's (the first comparison, 3 seeds at 3e5 steps, used 64x64 to fit one session)
actor_lr: 1.0e-3
critic_lr: 1.0e-3
alpha_lr: 1.0e-3
batch_size: 256
gamma: 0.99
tau: 0.005
start_steps: 500
update_after: 500
update_every: 100
updates_per_step: 1.0        # the toolkit's: 100 gradient steps every 100 env steps (the first comparison used 0.25)
policy_delay: 1
