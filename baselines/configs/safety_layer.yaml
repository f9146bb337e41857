# The linear safety layer (Dalal et al. 2018): a cost model c(s') ~ c(s) + g(s)'a fitted on random-action steps, then
# every action of the inner agent corrected to the nearest one predicted to cost at most cost_threshold.
# Defaults: g's network and Adam settings follow the safety layer's usual choices (docs/baselines.md).
base_agent: ppo              # any registered agent with a Box action space: ppo, ppo_lag, sac, ...
base_config: {}              # the inner agent's config keys; {} = its defaults
pretrain_steps: 10000        # first training steps: uniform random actions, collected to fit g
model_hidden_sizes: [64, 64]
model_activation: relu       # tanh or relu
model_lr: 1.0e-3             # Adam
model_epochs: 50             # passes over the pretraining data
model_minibatch_size: 256
cost_threshold: 0.1          # C: the largest predicted cost of the next step, c(s) + g(s)'a <= C
