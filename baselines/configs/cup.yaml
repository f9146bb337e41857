# CUP (Yang et al. 2022): per epoch PPO on A_r, then the projection step: PPO's passes (no critic steps) minimising
# mean(KL(pi || pi_improved) + nu coef r A_c), coef = (1 - gamma gae_lambda) / (1 - gamma); nu >= 0 raised by
# gradient ascent on J_c - d once per epoch, first. Defaults: OmniSafe's CUP.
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
target_kl: 0.01
max_grad_norm: 40.0
critic_l2: 0.001
init_log_std: 0.0
normalize_obs: true
standardize_advantages: true
cost_limit: null             # d; null = the env's cost limit (safegym info ID)
lagrangian_init: 0.001
lambda_lr: 0.035             # Adam on the loss -lambda (J_c - d), then clamped to [0, lambda_upper_bound]
lambda_upper_bound: 2.0
