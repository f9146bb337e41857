# SAC-Lagrangian, OmniSafe's episodic form (spec/baselines.md §3.4, §4.1): a cost critic, the actor loss
# (alpha log pi - min Q + lambda Q_c) / (1 + lambda), and lambda >= 0 by Adam ascent on J_c - d once per epoch from
# the episodes that finished in it. Defaults: OmniSafe's SACLag (its navigation overrides are in the spec).
hidden_sizes: [256, 256]
activation: relu
actor_lr: 3.0e-4
critic_lr: 3.0e-4
actor_weight_decay: 0.0      # > 0: AdamW for the actor
gamma: 0.99
tau: 0.005                   # Polyak: target <- (1 - tau) target + tau online
batch_size: 256
replay_size: 1000000         # capped at the run's budget
start_steps: 10000           # uniform random actions before the policy acts
update_after: 10000          # first gradient step after this many env steps
update_every: 1              # env steps between bursts of gradient steps
updates_per_step: 1.0        # update-to-data ratio: gradient steps per env step
policy_delay: 2              # actor and temperature step every policy_delay critic steps
alpha_init: 0.2
auto_alpha: true
alpha_lr: 3.0e-4
target_entropy: null         # null = -|A|
max_grad_norm: 40.0          # 0 = no clipping
steps_per_epoch: 2000        # how often episodic multipliers see the finished episodes
cost_limit: null             # d; null = the env's cost limit (or train's --cost-limit)
cost_gamma: 0.99
lagrangian_init: 0.001
lambda_lr: 1.0e-5            # Adam on -lambda (J_c - d), then clamped to [0, lambda_upper_bound]
lambda_upper_bound: 1.0e+9
lambda_warmup_epochs: 100    # lambda stays at its initial value for this many epochs
