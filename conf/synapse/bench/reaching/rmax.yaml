# rmax on reaching: its defaults but the learning rate eta = 0.001, which the tuning protocol chose
# (best final gain over each seed's frozen initial network, x1.47, on seeds 100, 101:
# experiments/tune_rules.py, results/rules/tuning/reaching.md). Written by `python experiments/tune_rules.py presets`.
defaults:
  - /synapse/rmax@_here_
  - _self_

eta: 0.001
