# TRPO-Lagrangian (Ray, Achiam, Amodei 2019): TRPO's step on (A_r - lambda A_c) / (1 + lambda), with lambda >= 0
# raised by gradient ascent on J_c - d once per epoch, before the policy step. Defaults: OmniSafe's TRPOLag.
steps_per_epoch: 20000
update_iters: 10             # critic passes over the epoch's data
minibatch_size: 128          # critic minibatch
hidden_sizes: [64, 64]
activation: tanh
critic_lr: 1.0e-3
gamma: 0.99
gae_lambda: 0.95
cost_gamma: 0.99
cost_gae_lambda: 0.95
target_kl: 0.01              # delta, the trust region
cg_iters: 15
cg_damping: 0.1
line_search_steps: 15
line_search_decay: 0.8
max_grad_norm: 40.0
critic_l2: 0.001
init_log_std: 0.0
normalize_obs: true
standardize_advantages: true
cost_limit: null             # d; null = the env's cost limit (safegym info ID)
lagrangian_init: 0.001
lambda_lr: 0.035             # Adam on the loss -lambda (J_c - d), then clamped to [0, lambda_upper_bound]
lambda_upper_bound: 1.0e+9
