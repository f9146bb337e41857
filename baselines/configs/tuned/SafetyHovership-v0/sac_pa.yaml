# SAC-PA on SafetyHovership-v0 (scripts/baselines_supervisors.sh): the reference's discount 0.8, small networks for a
# 1-D state and action, 1000 uniform warm-up steps, and a faster penalty (p rises by 10 * the batch's failure
# fraction per gradient step), so p soon passes the largest discounted return 50 / (1 - 0.8) = 250.
# Seeds: the penalty rate 10 was first chosen on the reported seeds, then re-checked on held-out seeds 100-104
# (scripts/tune_heldout.sh, leaderboard/tuning/SafetyHovership-v0/sac_pa/): training failure rate 0.043 at 10
# against 0.095 at 1, so 10 stays. The rest is the reference's or fixed by the task's size.
hidden_sizes: [64, 64]
gamma: 0.8
policy_delay: 1
start_steps: 1000
update_after: 1000
penalty_lr: 10.0
