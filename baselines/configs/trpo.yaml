# TRPO (Schulman et al. 2015): the natural-gradient step of the reward surrogate, scaled to the trust region's edge
# (KL delta = target_kl), with a backtracking line search that keeps the first fraction within delta whose surrogate
# does not fall. It ignores the cost. Defaults: OmniSafe's TRPO (the same as its CPO's where they share a key).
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
