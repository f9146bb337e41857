# Worst-Case SAC (Yang et al., AAAI 2021): SAC with a cost mean critic Q_c and a cost variance critic V_c; the actor
# pays (beta - damp) (Q_c + k(alpha) sqrt(V_c)) with beta = softplus(theta) learned against the per-step threshold
# d (1 - cost_gamma^T) / ((1 - cost_gamma) T). Defaults: the acl21/wcsac port and the toolkit's comparison
# (spec/baselines.md §7.2, §7.4): lr 1e-3 for every learner, batch 256, 256x256, tau 0.005, gamma 0.99, damp_scale 10,
# lr_scale 1; warm-up, update schedule and epoch length from the original code (500 random steps, updates from 500,
# 100 gradient steps every 100 env steps, 30000 steps per epoch). The comparison's cost limit is 15: pass it with
# `train --cost-limit 15` (cost_limit stays null here, i.e. the env's).
hidden_sizes: [256, 256]
activation: relu
actor_lr: 1.0e-3
critic_lr: 1.0e-3
actor_weight_decay: 0.0      # > 0: AdamW for the actor (WCSAC+)
gamma: 0.99
tau: 0.005                   # Polyak: target <- (1 - tau) target + tau online
batch_size: 256
replay_size: 1000000         # capped at the run's budget
start_steps: 500             # uniform random actions before the policy acts
update_after: 500            # first gradient step after this many env steps
update_every: 100            # env steps between bursts of gradient steps
updates_per_step: 1.0        # update-to-data ratio: gradient steps per env step
policy_delay: 1              # the original steps the actor with every critic step
alpha_init: 0.6931           # softplus(0), the original's initial temperature
auto_alpha: true
alpha_lr: 1.0e-3
target_entropy: null         # null = -|A|
max_grad_norm: 0.0           # 0 = no clipping (the original clips nothing)
steps_per_epoch: 30000
cost_limit: null             # d; null = the env's cost limit (or train --cost-limit)
risk_level: 0.5              # CVaR tail fraction alpha in (0, 1]; 1 = SAC-Lag with the per-step threshold
episode_horizon_for_threshold: null  # T of d_bar; null = the env's max_episode_steps
cost_gamma: 0.99             # discount of the cost critics and of d_bar
safety_lr: 1.0e-3            # Adam on beta's loss beta * mean(d_bar - Gamma(s, a_buf)) (lr * lr_scale 1)
damp_scale: 10.0             # damp = damp_scale * mean(d_bar - Gamma(s, a_buf)); 0 = plain Lagrangian
beta_init: 0.6931            # beta's initial value: softplus(0) as in the original
smoothing_epsilon: 0.0       # SR2L off in WCSAC (see wcsac_plus.yaml)
smoothing_weight: 0.0
smoothing_steps: 0
