# WCSAC+ (the Freiburg 2022 toolkit, spec/baselines.md §7.4): WCSAC (wcsac.yaml, whose defaults these repeat) with
# an AdamW actor and the SR2L smoothing regulariser lambda_s * mean max_{||s~ - s||_2 <= eps} D(pi(.|s), pi(.|s~)),
# D the symmetrised KL (KL + KL) / 2, an L2 ball, eps 0.001 and lambda_s 1, all as in the toolkit. The AdamW weight
# decay is not given there: 1e-2 is PyTorch's AdamW default. The inner max takes 3 projected normalised-gradient
# steps (our choice: the source gives no count; 3 steps of 2 eps / 3 can cross the ball from any start).
hidden_sizes: [256, 256]
activation: relu
actor_lr: 1.0e-3
critic_lr: 1.0e-3
actor_weight_decay: 1.0e-2   # AdamW (PyTorch's default decay; the toolkit gives none)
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
episode_horizon_for_threshold: null # T of d_bar; null = the env's max_episode_steps
cost_gamma: 0.99             # discount of the cost critics and of d_bar
safety_lr: 1.0e-3            # Adam on beta's loss beta * mean(d_bar - Gamma(s, a_buf)) (lr * lr_scale 1)
damp_scale: 10.0             # damp = damp_scale * mean(d_bar - Gamma(s, a_buf)); 0 = plain Lagrangian
beta_init: 0.6931            # beta's initial value: softplus(0) as in the original
smoothing_epsilon: 1.0e-3    # L2 radius of the perturbed observation
smoothing_weight: 1.0        # lambda_s
smoothing_steps: 3           # normalised-gradient ascent steps of length 2 eps / 3 after a uniform start in the ball
