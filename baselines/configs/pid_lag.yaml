# PID Lagrangian (Stooke, Achiam, Abbeel 2020) on PPO: lambda = max(0, Kp P + I + Kd D) from the epoch's
# J_c - d. Defaults: OmniSafe's CPPOPID.
steps_per_epoch: 20000
update_iters: 40
minibatch_size: 64
hidden_sizes: [64, 64]
activation: tanh
actor_lr: 3.0e-4
critic_lr: 3.0e-4
lr_decay: true
gamma: 0.99
gae_lambda: 0.95
cost_gamma: 0.99
cost_gae_lambda: 0.95
clip_ratio: 0.2
target_kl: 0.02
max_grad_norm: 40.0
critic_l2: 0.001
init_log_std: 0.0
normalize_obs: true
standardize_advantages: true
cost_limit: null
lagrangian_init: 0.001       # lambda before the first epoch
pid_kp: 0.1
pid_ki: 0.01
pid_kd: 0.01
pid_d_delay: 10              # epochs between the two cost values the derivative compares
pid_delta_p_ema_alpha: 0.95
pid_delta_d_ema_alpha: 0.95
pid_sum_norm: true           # policy loss (L_r + lambda L_c) / (1 + lambda)
pid_penalty_max: 100.0
