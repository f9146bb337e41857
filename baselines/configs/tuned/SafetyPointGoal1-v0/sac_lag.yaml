# SAC-Lag on SafetyPointGoal1-v0 at cost limit 15 (scripts/baselines_point_goal1_wcsac.sh): wcsac.yaml's shared
# settings, with the episodic multiplier made fast enough to act within 3e5 steps (OmniSafe's lambda_lr 1e-5 and
# 100 warm-up epochs would leave lambda at its initial value for the whole run).
# Seeds: lambda_lr 0.01 was set by reasoning about the budget, not by comparing runs. Since the per-step SAC-Lag
# (wcsac at risk level 1) is the toolkit's, this episodic form is no longer in the comparison's script.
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
lagrangian_init: 0.001
lambda_lr: 0.01
lambda_warmup_epochs: 0
