# Projection-Based Constrained Policy Optimization (Yang et al. 2020): the reward's TRPO step, then its projection
# onto the linearised cost constraint c + b'x <= 0 in the KL (H-norm) or L2 metric, then a backtracking line search
# that keeps the first fraction within delta whose cost surrogate rises by at most max(-c, 0). Defaults: OmniSafe's
# PCPO.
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
line_search_steps: 200       # OmniSafe's PCPO tries 200 fractions (CPO 15)
line_search_decay: 0.8
max_grad_norm: 40.0
critic_l2: 0.001
init_log_std: 0.0
normalize_obs: true
standardize_advantages: true
cost_limit: null
projection: kl               # the metric of the projection: kl (the paper's, OmniSafe's) | l2
constraint_units: episode    # c = J_c - d (OmniSafe's) | per_step: c = (J_c - d) / mean episode length
