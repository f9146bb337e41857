# Recovery RL (Thananjeyan et al. 2021), model-free recovery: SAC's task policy behind a shield. A safety critic
# Q_risk (twin, the larger value used) learns the discounted probability of a future violation,
# Q_risk = c + (1 - c) risk_gamma E[Q_risk(s', a')] with c = 1[cost > 0], first on the warm-up's uniform random steps
# (risk_pretrain_updates updates when the warm-up ends), then beside every gradient step; a recovery policy learns
# to minimise it; after the warm-up, a task action with Q_risk > risk_threshold is replaced by the recovery policy's.
# SAC's settings are OmniSafe's (sac.yaml); risk_gamma and risk_threshold are ours, not tuned (the paper tunes both
# per task).
hidden_sizes: [256, 256]
activation: relu
actor_lr: 3.0e-4
critic_lr: 3.0e-4
actor_weight_decay: 0.0      # > 0: AdamW for the actor
gamma: 0.99
tau: 0.005                   # Polyak: target <- (1 - tau) target + tau online
batch_size: 256
replay_size: 1000000         # capped at the run's budget
start_steps: 10000           # uniform random actions before the policy acts
update_after: 10000          # first gradient step after this many env steps
update_every: 1              # env steps between bursts of gradient steps
updates_per_step: 1.0        # update-to-data ratio: gradient steps per env step
policy_delay: 2              # actor and temperature step every policy_delay critic steps
alpha_init: 0.2
auto_alpha: true
alpha_lr: 3.0e-4
target_entropy: null         # null = -|A|
max_grad_norm: 40.0          # 0 = no clipping
steps_per_epoch: 2000        # how often episodic multipliers see the finished episodes
risk_gamma: 0.8              # the safety critic's discount
risk_threshold: 0.3          # epsilon_risk: the shield acts above it
risk_lr: 3.0e-4
risk_tau: 0.005              # Polyak for the safety critic's targets
recovery_lr: 3.0e-4
risk_pretrain_updates: 5000  # Q_risk and recovery updates on the warm-up data before the shield acts
