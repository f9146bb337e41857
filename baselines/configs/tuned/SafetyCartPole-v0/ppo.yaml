# PPO on SafetyCartPole-v0 (scripts/baselines_cartpole.sh): 2000-step epochs, so 1e5 steps make 50 updates
# (the default 20000 is sized for 1000-step navigation episodes).
# Seeds: not tuned (the epoch length follows from the episode length, not from runs).
steps_per_epoch: 2000
