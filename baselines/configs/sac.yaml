# SAC (Haarnoja et al. 2018), the unconstrained off-policy reference: tanh-squashed Gaussian actor, twin reward
# critics with Polyak-averaged targets. Defaults: OmniSafe's off-policy SAC (spec/baselines.md §3.4), with the
# temperature tuned (auto_alpha) towards the entropy -|A| as in Haarnoja et al.'s second paper.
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
