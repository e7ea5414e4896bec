# eh on lane_following: its defaults but the learning rate eta = 1e-06, which the tuning protocol chose
# (best final gain over each seed's frozen initial network, x1.35, on seeds 100, 101:
# experiments/tune_rules.py, results/rules/tuning/lane_following.md). Written by `python experiments/tune_rules.py presets`.
defaults:
  - /synapse/eh@_here_
  - _self_

eta: 1e-06
