# The learned safety supervisor LSS (spec/baselines.md §8): SAC-PA with the reward ignored (reward_scale 0, the
# same as the env's task=none), so the soft critics value staying alive against the failure penalty; its estimate
# of the viable set is Q_V = {(s, a): min(Q1, Q2) > 0}. Train it first, then start tl_ss from its checkpoint.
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
reward_scale: 0.0
penalty_init: 0.0            # p: the critics learn reward_scale * r - p * c
penalty_lr: 1.0              # p <- p + penalty_lr * mean(c over the batch): the gradient step on L(p) = -p mean(c)
