# WCSAC+ on SafetyPointGoal1-v0 at cost limit 15 (scripts/baselines_point_goal1_wcsac.sh): wcsac.yaml's settings;
# AdamW and the smoothing regulariser come from the agent's defaults (baselines/configs/wcsac_plus.yaml).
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
