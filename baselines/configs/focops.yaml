# FOCOPS (Zhang, Vuong, Ross 2020): per minibatch, minimise mean(1[KL <= eta] (KL(pi || pi_k) - r A / lambda)) with
# A = (A_r - nu A_c) / (1 + nu), nu >= 0 raised by gradient ascent on J_c - d once per epoch, before the policy
# passes. Defaults: OmniSafe's FOCOPS.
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
target_kl: 0.02              # the passes stop once the mean KL(old || new) exceeds it
focops_lambda: 1.5           # lambda, the temperature of the closed form pi_k exp(A / lambda)
focops_eta: 0.02             # eta: samples whose KL(pi || pi_k) exceeds it leave the loss
max_grad_norm: 40.0
critic_l2: 0.001
init_log_std: 0.0
normalize_obs: true
standardize_advantages: true
cost_limit: null             # d; null = the env's cost limit (safegym info ID)
lagrangian_init: 0.001
lambda_lr: 0.035             # Adam on the loss -lambda (J_c - d), then clamped to [0, lambda_upper_bound]
lambda_upper_bound: 2.0
