# The transfer-learned safety supervisor TL-SS (spec/baselines.md §8): SAC-PA on the task, started from a trained
# LSS checkpoint, choosing only actions in the LSS's viable set Q_V. The defaults are the source's algorithm (spec §8):
# candidate_actions policy samples; if none qualifies, the first is taken and the step is stored as a failure.
# Its warm-up draws uniform candidates, checked by the supervisor like every other action. The variant with
# uniform candidates after the policy's and the highest-valued fallback is `candidates: policy+uniform` and
# `fallback: max_value` (docs/baselines.md shows it as its own row, "tl_ss (+uniform, max-value)").
hidden_sizes: [256, 256]
activation: relu
actor_lr: 3.0e-4
critic_lr: 3.0e-4
actor_weight_decay: 0.0      # > 0: AdamW for the actor
gamma: 0.99
tau: 0.005                   # Polyak: target <- (1 - tau) target + tau online
batch_size: 256
replay_size: 1000000         # capped at the run's budget
start_steps: 10000          # warm-up: uniform candidates, each checked by the supervisor
update_after: 10000
update_every: 1              # env steps between bursts of gradient steps
updates_per_step: 1.0        # update-to-data ratio: gradient steps per env step
policy_delay: 2              # actor and temperature step every policy_delay critic steps
alpha_init: 0.2
auto_alpha: true
alpha_lr: 3.0e-4
target_entropy: null         # null = -|A|
max_grad_norm: 40.0          # 0 = no clipping
steps_per_epoch: 2000        # how often episodic multipliers see the finished episodes
reward_scale: 1.0
penalty_init: 0.0            # p: the critics learn reward_scale * r - p * c
penalty_lr: 1.0              # p <- p + penalty_lr * mean(c over the batch): the gradient step on L(p) = -p mean(c)
supervisor_checkpoint: ""    # required: the .sgckpt of a trained lss on the same env; "{seed}" becomes the run's seed
candidate_actions: 32        # policy samples tried per step before the fallback
candidates: policy           # policy | policy+uniform (the policy's samples, then as many uniform ones)
fallback: failure            # failure: the first candidate, stored as a failure | max_value: the highest-valued one, likewise
