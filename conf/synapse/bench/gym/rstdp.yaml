# rstdp on gym: its defaults but the learning rate lr = 0.0001, which the tuning protocol chose
# (best final gain over each seed's frozen initial network, x2.74, on seeds 100, 101:
# experiments/tune_rules.py, results/rules/tuning/gym.md). Written by `python experiments/tune_rules.py presets`.
defaults:
  - /synapse/rstdp@_here_
  - _self_

lr: 0.0001
