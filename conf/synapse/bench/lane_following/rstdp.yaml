# rstdp on lane_following: its defaults but the learning rate lr = 1e-08, which the tuning protocol chose
# (best final gain over each seed's frozen initial network, x1.19, on seeds 100, 101:
# experiments/tune_rules.py, results/rules/tuning/lane_following.md). Written by `python experiments/tune_rules.py presets`.
defaults:
  - /synapse/rstdp@_here_
  - _self_

lr: 1e-08
