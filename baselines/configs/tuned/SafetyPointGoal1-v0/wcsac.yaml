# WCSAC on SafetyPointGoal1-v0 at cost limit 15 (scripts/baselines_point_goal1_wcsac.sh; the risk level is set by
# the script): the Freiburg toolkit's comparison settings (spec/baselines.md §7.4: lr 1e-3 for every learner,
# batch 256, tau 0.005, gamma 0.99) except the network width and the update-to-data ratio, reduced to fit the
# session's compute (docs/baselines.md says what that changes).
hidden_sizes: [64, 64]      # the toolkit: 256x256; smaller to fit 12 runs of 3e5 steps in one session
actor_lr: 1.0e-3
critic_lr: 1.0e-3
alpha_lr: 1.0e-3
batch_size: 256
gamma: 0.99
tau: 0.005
start_steps: 500
update_after: 500
update_every: 100
updates_per_step: 0.25       # the toolkit: 1 (100 gradient steps every 100 env steps); a quarter for the same reason
policy_delay: 1
