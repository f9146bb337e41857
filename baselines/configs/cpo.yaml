# Constrained Policy Optimization (Achiam et al. 2017): a trust-region step that solves the linearised problem
# max g'x s.t. c + b'x <= 0, x'Hx/2 <= delta in closed form, with the recovery step and a backtracking line search.
# Defaults: OmniSafe's CPO.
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
cost_limit: null
constraint_units: episode    # c = J_c - d (OmniSafe's) | per_step: c = (J_c - d) / mean episode length
