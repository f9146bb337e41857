# Projected PPO (EPFL 2021): PPO's gradient steps, each followed by a projection of the parameters onto the
# half-space of the linearised cost constraint g_C'(theta - theta_k) + J_C <= d; when the constraint is violated at
# theta_k, first a step along the cost gradient onto its boundary. Defaults: PPO's and the env's cost limit.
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
recovery_max_step: 0.3          # the fallback's longest step per epoch (parameter-space norm)
