# mstdp on gym: its defaults but the learning rate gamma = 0.01, which the tuning protocol chose
# (best final gain over each seed's frozen initial network, x2.31, on seeds 100, 101:
# experiments/tune_rules.py, results/rules/tuning/gym.md). Written by `python experiments/tune_rules.py presets`.
defaults:
  - /synapse/mstdp@_here_
  - _self_

gamma: 0.01
