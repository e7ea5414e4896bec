# mstdpet on lane_following: its defaults but the learning rate gamma = 1e-08, which the tuning protocol chose
# (best final gain over each seed's frozen initial network, x0.968, on seeds 100, 101:
# experiments/tune_rules.py, results/rules/tuning/lane_following.md). Written by `python experiments/tune_rules.py presets`.
defaults:
  - /synapse/mstdpet@_here_
  - _self_

gamma: 1e-08
